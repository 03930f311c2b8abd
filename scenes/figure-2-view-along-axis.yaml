# Figure 2 of the handout: the view along the axis.
# The "top-down" view: the camera looks straight down the unit axis a (a seen
# end-on, pointing at the viewer), with v pointing straight out to the right.
# Seen this way, R(v) is v turned by theta in the plane of the picture, the tip
# moving on a circle centred on a: it looks like a rotation in 2D.
cgem: 1

settings:
  size: [2400, 1800]          # print: 2400 px wide (type and lines scale with the frame)
  duration: 1
  theme: light

values:
  a: {normalize: [1, 2, 2]}
  v: [1.6, 0, 0]
  theta: 2pi/3
  Rv: {rotate: v, axis: a, angle: theta}
  center: {parallel: v, axis: a}          # the circle's centre, on a
  radial: {perpendicular: v, axis: a}
  axis_tip: {scale: a, by: 2.0}

camera:
  look_along: {axis: a, right: v, distance: 7.9, target: center}
  fov: 30deg

objects:
  - arc: {center: center, axis: a, start: radial, angle: 2pi, color: gold, radius: 0.008, opacity: 0.5}
  - arc: {center: center, axis: a, start: radial, angle: theta, color: gold, radius: 0.014}
  - angle: {center: center, axis: a, start: v, angle: theta, radius: 0.45, tube: 0.014, color: black, label: "*θ*", label_size: 34}
  - arrow: {to: v, color: blue, radius: 0.032, label: "**v**", label_size: 34}
  - arrow: {to: Rv, color: purple, radius: 0.032, label: "R(**v**)", label_size: 34}
  - arrow: {to: axis_tip, color: red, radius: 0.034, label: "**a**", label_size: 34, offset: [-52, 48]}   # pinned below-left of the ⊙: auto-placement sets it on the shaft of v

alt: "The top-down view, looking straight down the red axis a, which is seen end-on: the blue vector v points to the right and R(v), in purple, is v turned by θ about a. Their tips lie on a gold circle centred on a, so the rotation looks like a rotation in 2D."
