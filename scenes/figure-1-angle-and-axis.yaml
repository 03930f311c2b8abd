# Figure 1 of the handout: the angle and axis of rotation for R.
# The unit axis a, and a curved arrow turning about it by theta: R is the
# rotation about a by theta. Beside it, a vector v and its image R(v): the tip
# of v moves by theta along a circle about a, centred on a.
cgem: 1

settings:
  size: [2400, 1800]          # print: 2400 px wide (type and lines scale with the frame)
  duration: 1
  theme: light

values:
  a: {normalize: [1, 2, 2]}            # the unit axis (1, 2, 2)/3
  v: [1.6, 0, 0]
  theta: 2pi/3
  Rv: {rotate: v, axis: a, angle: theta}
  center: {parallel: v, axis: a}       # the centre of the circle the tip of v moves on
  radial: {perpendicular: v, axis: a}
  axis_tip: {scale: a, by: 2.3}
  turn_center: {scale: a, by: 1.6}
  # The view: a points up the page, leaning a little right; the camera leans
  # 50deg off a towards the middle of the turn, so the turn is seen in front.
  middle: {normalize: {rotate: radial, axis: a, angle: {scale: theta, by: 0.5}}}
  view: {normalize: {add: [{scale: a, by: {cos: 50deg}}, {scale: middle, by: {sin: 50deg}}]}}
  right: {rotate: {cross: [a, view]}, axis: view, angle: 12deg}   # a leans a little to the right
  look_at: {add: [center, {scale: a, by: 0.35}]}

camera:
  look_along: {axis: view, right: right, distance: 7.4, target: look_at}
  fov: 30deg

objects:
  - arrow: {to: axis_tip, color: red, radius: 0.034, label: "**a**", label_size: 36}
  # v, the circle its tip moves on, and R(v): solid, so they print well
  - arc: {center: center, axis: a, start: radial, angle: 2pi, color: gold, radius: 0.008, opacity: 0.8}
  - line: {from: center, to: v, color: gray, dashed: true, radius: 0.005, opacity: 0.7}
  - line: {from: center, to: Rv, color: gray, dashed: true, radius: 0.005, opacity: 0.7}
  - arrow: {to: v, color: blue, radius: 0.026, label: "**v**", label_size: 32}
  - arrow: {to: Rv, color: purple, radius: 0.026, label: "R(**v**)", label_size: 32}
  # the curved arrow for theta, around the axis
  - angle: {center: turn_center, axis: a, start: v, angle: theta, radius: 0.4, tube: 0.016, color: black, label: "*θ*", label_size: 36, offset: [92, -22]}   # pinned beside the head: auto-placement tucks it against the shaft of a

alt: "The red unit axis a with a black curved arrow turning about it by the angle θ. The blue vector v and its image R(v), in purple, have their tips on a gold circle about a, centred on a, with dashed radii from the centre to each tip."
