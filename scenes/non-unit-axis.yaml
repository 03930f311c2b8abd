# Beyond the handout: what goes wrong with a non-unit axis.
# Left: the true rotation R about the unit axis a = (1, 2, 2)/3 turns a cube and
# the coordinate axes rigidly. Right: F, the same closed-form formula fed
# b = (1, 2, 2), of length 3, without normalizing: lengths and angles change, the
# cube shears and swells, det != 1. Then the handout's warning, line by line: it is
# not a rotation, not even a scale composed with one, and so the formula must be
# given a unit axis (systems normalize it, or scale the angle by its length).
# (cgem warns about the non-unit axis when it loads this scene: as it should.)
#
# Composed for 16:9 and 4:3: the 3D picture stays within the middle 880 columns
# (at 720 rows), the left texts are anchored to the left edge and the right texts
# to the right edge. Both panels use the same cube edge k, so sizes compare.
cgem: 1

settings:
  size: [1280, 720]
  fps: 30
  duration: 14          # 1 s hold, 6 s turn, 1 s hold, the warning in 3 steps, 2.5 s hold

colors:
  rx: brown
  ry: olive
  rz: navy
  # the formula fed the non-unit b: gold, a colour no symbol of the lesson's
  # vectors uses; a darker gold for its texts, so that they read on white
  formula: gold
  formula_ink: "#85650a"
  readout: [0.3, 0.3, 0.3]

values:
  a: {normalize: [1, 2, 2]}
  b: [1, 2, 2]
  theta:
    track:
      - [0, 0]
      - [1, 0]
      - [7, 40deg, ease-in-out]
  k: 0.66                                        # cube edge, for the picture
  L: [1.03, -1.23, 0.1]                          # left panel's origin
  R: [-0.4, 0.48, -0.15]                         # right panel's origin (not the rotation R)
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
  L_axis: {add: [L, {scale: a, by: 1.4}]}
  R_axis: {add: [R, {scale: a, by: 1.4}]}
  L_x: {add: [L, Rx]}
  L_y: {add: [L, Ry]}
  L_z: {add: [L, Rz]}
  R_x: {add: [R, Fx]}
  R_y: {add: [R, Fy]}
  R_z: {add: [R, Fz]}

# One view for the whole shot: from near the cube's diagonal, so that each panel's
# three columns fan out to the silhouette (their labels outside it) at every theta,
# with a still 35 deg off the line of sight; the panels sit side by side across it.
camera:
  orbit: {azimuth: 40deg, elevation: 14deg, distance: 9.8, target: [-0.1, 0.12, 0.44]}

objects:
  # the true rotation
  - box: {origin: L, edges: [Rx, Ry, Rz], color: gray, opacity: 0.2}
  - arrow: {from: L, to: L_axis, color: red, radius: 0.025, label: "**a**"}
  - arrow: {from: L, to: L_x, color: rx, radius: 0.024, label: "R(*x*)", label_size: 24}
  - arrow: {from: L, to: L_y, color: ry, radius: 0.024, label: "R(*y*)", label_size: 24}
  - arrow: {from: L, to: L_z, color: rz, radius: 0.024, label: "R(*z*)", label_size: 24}
  # the formula with the non-unit b
  - box: {origin: R, edges: [Fx, Fy, Fz], color: formula, opacity: 0.28}
  - arrow: {from: R, to: R_axis, color: red, radius: 0.025, label: "**b**/3"}
  - arrow: {from: R, to: R_x, color: rx, radius: 0.024, label: "F(*x*)", label_size: 24}
  - arrow: {from: R, to: R_y, color: ry, radius: 0.024, label: "F(*y*)", label_size: 24}
  - arrow: {from: R, to: R_z, color: rz, radius: 0.024, label: "F(*z*)", label_size: 24}
  # titles and readouts: the left column anchored to the left edge, the right one to
  # the right edge
  - text: {text: "R: the rotation about the unit **a**", position: [40, 24], size: 26}
  - text: {text: "*θ* = ${theta:deg}", position: [40, 60], size: 24, color: black}
  - text: {text: "|R(*x*)| = ${len_R:.3}    det = ${det_R:.3}", position: [40, 94], size: 24, color: readout}
  - text: {text: "∠(R(*x*), R(*y*)) = ${angle_R:deg}", position: [40, 128], size: 24, color: readout}
  - text: {text: "F: the formula fed **b** = (1, 2, 2)", position: [-40, 24], anchor: top-right, size: 26, color: formula_ink}
  - text: {text: "|**b**| = 3, not normalized", position: [-40, 60], anchor: top-right, size: 24, color: formula_ink}
  - text: {text: "|F(*x*)| = ${len_F:.3}    det = ${det_F:.3}", position: [-40, 94], anchor: top-right, size: 24, color: formula_ink}
  - text: {text: "∠(F(*x*), F(*y*)) = ${angle_F:deg}", position: [-40, 128], anchor: top-right, size: 24, color: formula_ink}
  # the handout's warning, a line at a time
  - text: {text: "With a non-unit axis, **M**_R is not a rotation: lengths and angles change.", position: [40, -104], anchor: bottom-left, size: 24, show: [8, end], fade: 0.5}
  - text: {text: "It is not a rotation, not even a scale composed with one.", position: [40, -70], anchor: bottom-left, size: 24, show: [9.5, end], fade: 0.5}
  - text: {text: "Systems commonly normalize the axis or scale the angle by |**b**|: the formula must get a unit **a**.", position: [40, -36], anchor: bottom-left, size: 24, show: [11, end], fade: 0.5}

captions:
  - {at: [0, 1.5], text: "Left: the rotation R about the unit axis a, applied to a cube and the x, y, z axes."}
  - {at: [1.5, 3.2], text: "Right: F, the same formula fed b = (1, 2, 2), of length 3, not normalized."}
  - {at: [3.2, 5], text: "As θ grows, the left cube turns rigidly: |R(x)| = 1, det = 1, right angles stay."}
  - {at: [5, 7], text: "The right cube shears and swells: F changes lengths and angles."}
  - {at: [7, 8.5], text: "At θ = ${theta:.0deg}: |F(x)| = ${len_F:.2} and det F = ${det_F:.1}, against 1 for R."}
  - {at: [8.5, 10], text: "With a non-unit axis the formula is not a rotation: lengths and angles change."}
  - {at: [10, 11.5], text: "It is not even a scale composed with a rotation."}
  - {at: [11.5, 14], text: "So the axis must be a unit vector; systems normalize it or scale the angle by |b|."}
alt: "Side by side, a cube and the coordinate axes are turned by θ up to 40°: on the left by the true rotation about the unit axis a = (1, 2, 2)/3, which keeps them rigid, and on the right by the same formula fed the non-unit b = (1, 2, 2), which shears and enlarges the cube, stretching F(x) to length about 2.18 with determinant about 12.4. Warnings then state that with a non-unit axis the result is not a rotation, not even a scale composed with one, so the axis must be a unit vector."
