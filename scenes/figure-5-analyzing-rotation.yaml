# Figure 5 of the handout: analyzing the rotation.
# The top-down view again, looking straight down the unit axis a (seen end-on),
# now with the perpendicular part v_perp pointing to the right: R(v_perp) is
# v_perp turned by theta on the circle of radius |v_perp| about a, exactly as
# in a two-dimensional rotation.
cgem: 1

settings:
  size: [2400, 1800]          # print: 2400 px wide (type and lines scale with the frame)
  duration: 1
  theme: light

values:
  a: {normalize: [1, 2, 2]}
  v: [1.6, 0, 0]
  theta: 2pi/3
  vperp: {perpendicular: v, axis: a}          # v - (a.v) a
  Rvperp: {rotate: vperp, axis: a, angle: theta}
  axis_tip: {scale: a, by: 1.2}

camera:
  look_along: {axis: a, right: vperp, distance: 7.9, target: [0, 0, 0]}
  fov: 30deg

objects:
  - arc: {axis: a, start: vperp, angle: 2pi, color: gold, radius: 0.008, opacity: 0.5}
  - arc: {axis: a, start: vperp, angle: theta, color: gold, radius: 0.014}
  - angle: {axis: a, start: vperp, angle: theta, radius: 0.42, tube: 0.014, color: black, label: "*θ*", label_size: 34}
  - arrow: {to: vperp, color: orange, radius: 0.032, label: "**v**_⊥", label_size: 34}
  - arrow: {to: Rvperp, color: magenta, radius: 0.032, label: "R(**v**_⊥)", label_size: 34}
  - arrow: {to: axis_tip, color: red, radius: 0.034, label: "**a**", label_size: 34, offset: [-52, 48]}

alt: "The top-down view, looking straight down the red axis a, seen end-on: v⊥, in orange, points to the right and R(v⊥), in magenta, is v⊥ turned by θ. Both lie on a gold circle of radius |v⊥| centred on a, just as in a 2D rotation."
