# Figure 8 of the handout: the relationship between v and a.
# phi is the angle between the unit axis a and v. Dropping from the tip of v
# to the axis gives v_perp, the side opposite phi in a right triangle whose
# hypotenuse is v: |v_perp| = |v| sin phi (= |a x v|, since |a| = 1).
cgem: 1

settings:
  size: [2400, 1800]          # print: 2400 px wide (type and lines scale with the frame)
  duration: 1
  theme: light

values:
  a: {normalize: [1, 2, 2]}
  v: [1.6, 0, 0]
  vpar: {parallel: v, axis: a}              # the foot of the drop, on a
  vperp: {perpendicular: v, axis: a}
  phi: {angle_between: [a, v]}
  len_vperp: {length: vperp}
  v_sin_phi: {scale: {length: v}, by: {sin: phi}}
  len_axv: {length: {cross: [a, v]}}
  axis_tip: {scale: a, by: 1.7}
  vperp_mid: {add: [vpar, {scale: vperp, by: 0.5}]}
  # the right angle at the foot of the drop
  k: 0.16
  mark_par: {subtract: [vpar, {scale: a, by: k}]}
  mark_perp: {add: [vpar, {scale: {normalize: vperp}, by: k}]}
  mark_corner: {add: [mark_par, {scale: {normalize: vperp}, by: k}]}

camera:
  # square on to the plane of a and v, a little from above (as Figure 4)
  orbit: {azimuth: -78deg, elevation: 34deg, distance: 5.6, target: [0.72, 0.26, 0.46]}
  fov: 30deg

objects:
  - arrow: {to: axis_tip, color: red, radius: 0.028, label: "**a**", label_size: 34}
  - arrow: {to: v, color: blue, radius: 0.03, label: "**v**", label_size: 34}
  # the drop from the tip of v to the axis: v_perp
  - arrow: {from: vpar, to: v, color: orange, radius: 0.026}
  # pinned outside the triangle: the automatic spot lies inside it, between v_perp and v
  - label: {at: vperp_mid, text: "**v**_⊥", color: orange, offset: [30, -24], size: 34}
  - line: {from: mark_par, to: mark_corner, radius: 0.006}
  - line: {from: mark_corner, to: mark_perp, radius: 0.006}
  # phi, from a to v
  - angle: {from: a, to: v, radius: 0.3, tube: 0.01, color: black, label: "*φ*", label_size: 34}
  - text: {text: "|**v**_⊥| = |**v**| sin *φ*", position: [48, 40], size: 36}
  - text: {text: "|**v**_⊥| = ${len_vperp:.3},   |**v**| sin *φ* = ${v_sin_phi:.3},   |**a** × **v**| = ${len_axv:.3},   *φ* = ${phi:deg}", position: [48, -44], anchor: bottom-left, size: 26, color: [0.3, 0.3, 0.3]}

alt: "The red unit axis a and the blue vector v with the angle φ between them; dropping at a right angle from the tip of v to a gives v⊥, in orange, the side opposite φ in a right triangle whose hypotenuse is v. The formula |v⊥| = |v| sin φ is shown, with readouts showing that |v⊥|, |v| sin φ and |a × v| are all 1.508."
