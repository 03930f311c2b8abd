# Beyond the handout: what goes wrong with a non-unit axis.
# Left: the true rotation about the unit axis a = (1, 2, 2)/3 turns a cube and
# the coordinate axes rigidly. Right: the same formula fed b = (1, 2, 2), of
# length 3, without normalizing: lengths and angles change, the cube shears and
# swells, det != 1. It is not a rotation, not even a scaled one.
# (cgem warns about the non-unit axis when it loads this scene: as it should.)
cgem: 1

settings:
  size: [1280, 720]
  fps: 30
  duration: 9

colors:
  rx: brown
  ry: olive
  rz: navy

values:
  a: {normalize: [1, 2, 2]}
  b: [1, 2, 2]
  theta:
    track:
      - [0, 0]
      - [1, 0]
      - [7.5, 40deg, ease-in-out]
  k: 0.5                                         # cube edge, for the picture
  L: [0, -1.75, -0.35]                           # left panel's origin
  R: [0, 1.35, -0.6]                             # right panel's origin
  Rx: {scale: {rotate: [1, 0, 0], axis: a, angle: theta}, by: k}
  Ry: {scale: {rotate: [0, 1, 0], axis: a, angle: theta}, by: k}
  Rz: {scale: {rotate: [0, 0, 1], axis: a, angle: theta}, by: k}
  Fx: {scale: {formula_unnormalized: [1, 0, 0], axis: b, angle: theta}, by: k}
  Fy: {scale: {formula_unnormalized: [0, 1, 0], axis: b, angle: theta}, by: k}
  Fz: {scale: {formula_unnormalized: [0, 0, 1], axis: b, angle: theta}, by: k}
  len_R: {divide: {length: Rx}, by: k}
  len_F: {divide: {length: Fx}, by: k}
  det_R: {divide: {dot: [Rx, {cross: [Ry, Rz]}]}, by: {scale: k, by: {scale: k, by: k}}}
  det_F: {divide: {dot: [Fx, {cross: [Fy, Fz]}]}, by: {scale: k, by: {scale: k, by: k}}}
  angle_R: {angle_between: [Rx, Ry]}
  angle_F: {angle_between: [Fx, Fy]}
  L_axis: {add: [L, {scale: a, by: 1.9}]}
  R_axis: {add: [R, {scale: a, by: 1.9}]}
  L_x: {add: [L, Rx]}
  L_y: {add: [L, Ry]}
  L_z: {add: [L, Rz]}
  R_x: {add: [R, Fx]}
  R_y: {add: [R, Fy]}
  R_z: {add: [R, Fz]}

camera:
  orbit: {azimuth: {track: [[0, -8deg], [9, 8deg]]}, elevation: 16deg, distance: 9.5, target: [0, 0, 0.55]}

objects:
  # the true rotation
  - box: {origin: L, edges: [Rx, Ry, Rz], color: blue, opacity: 0.22}
  - arrow: {from: L, to: L_axis, color: red, radius: 0.025, label: "**a**"}
  - arrow: {from: L, to: L_x, color: rx, radius: 0.022}
  - arrow: {from: L, to: L_y, color: ry, radius: 0.022}
  - arrow: {from: L, to: L_z, color: rz, radius: 0.022}
  # the formula with the non-unit b
  - box: {origin: R, edges: [Fx, Fy, Fz], color: magenta, opacity: 0.22}
  - arrow: {from: R, to: R_axis, color: red, radius: 0.025, label: "**b**/3"}
  - arrow: {from: R, to: R_x, color: rx, radius: 0.022}
  - arrow: {from: R, to: R_y, color: ry, radius: 0.022}
  - arrow: {from: R, to: R_z, color: rz, radius: 0.022}
  - text: {text: "rotation about the unit axis **a**", position: [320, 44], anchor: top, size: 30}
  - text: {text: "the formula fed **b** = (1, 2, 2), |**b**| = 3", position: [960, 44], anchor: top, size: 30, color: magenta}
  - text: {text: "*θ* = ${theta:deg}", position: [640, 100], anchor: top, size: 28, color: gray}
  - text: {text: "|M**e**_*x*| = ${len_R:.3}   det = ${det_R:.3}   ∠(M**e**_*x*, M**e**_*y*) = ${angle_R:deg}", position: [320, -44], anchor: bottom, size: 22}
  - text: {text: "|M**e**_*x*| = ${len_F:.3}   det = ${det_F:.3}   ∠(M**e**_*x*, M**e**_*y*) = ${angle_F:deg}", position: [960, -44], anchor: bottom, size: 22, color: magenta}
