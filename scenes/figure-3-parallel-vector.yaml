# Figure 3 of the handout: rotation of a vector parallel to a.
# When v is parallel to the axis (here v = 1.4 a), the rotation about a by
# theta leaves it where it is: R(v), computed by the math core like any other
# rotation, lands exactly on v.
cgem: 1

settings:
  size: [2400, 1800]          # print: 2400 px wide (type and lines scale with the frame)
  duration: 1
  theme: light

values:
  a: {normalize: [1, 2, 2]}
  theta: 2pi/3
  v: {scale: a, by: 1.4}                  # parallel to a
  Rv: {rotate: v, axis: a, angle: theta}  # = v
  gap: {length: {subtract: [Rv, v]}}      # 0 up to rounding
  axis_tip: {scale: a, by: 2.2}
  turn_center: {scale: a, by: 0.75}
  # The same view as Figure 1: a up the page, the camera 50deg off a.
  ref: {normalize: {perpendicular: [1, 0, 0], axis: a}}
  middle: {rotate: ref, axis: a, angle: {scale: theta, by: 0.5}}
  view: {normalize: {add: [{scale: a, by: {cos: 55deg}}, {scale: middle, by: {sin: 55deg}}]}}
  right: {rotate: {cross: [a, view]}, axis: view, angle: 12deg}
  look_at: {scale: a, by: 1.1}

camera:
  look_along: {axis: view, right: right, distance: 6.1, target: look_at}
  fov: 30deg

objects:
  - arrow: {to: axis_tip, color: red, radius: 0.03, label: "**a**", label_size: 36}
  # v; R(v) lands on it (the purple label sits at the computed R(v)). The two
  # labels are pinned side by side to the right of the tip, so that they read
  # as one, "v = R(v)", and the shaft of a does not run between them.
  - arrow: {to: v, color: blue, radius: 0.046}
  - label: {at: v, text: "**v**", color: blue, offset: [36, 4], size: 36}
  - label: {at: Rv, text: "= R(**v**)", color: purple, offset: [104, 4], size: 36}
  # the turn about a, which does nothing to v
  - angle: {center: turn_center, axis: a, start: ref, angle: theta, radius: 0.36, tube: 0.016, color: black, label: "*θ*", label_size: 36, offset: [103, -21]}   # pinned beside the head, clear of v
  - text: {text: "R(**v**) = **v** when **v** ∥ **a**", position: [48, 44], size: 36}
  - text: {text: "|R(**v**) − **v**| = ${gap:.3}", position: [48, -44], anchor: bottom-left, size: 28, color: [0.3, 0.3, 0.3]}

alt: "A blue vector v lying along the red axis a, with a curved arrow for the rotation by θ about a. R(v) lands exactly on v, as the caption R(v) = v when v ∥ a and the readout |R(v) − v| = 0.000 state."
