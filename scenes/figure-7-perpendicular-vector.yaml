# Figure 7 of the handout: the vector perpendicular to v_perp.
# The view of Figure 5 turned slightly, so that the unit axis a can be seen:
# the direction "straight up" in the top-down view is a x v_perp, perpendicular
# to both a and v_perp, lying in the plane perpendicular to a, as long as v_perp.
cgem: 1

settings:
  size: [2400, 1800]          # print: 2400 px wide (type and lines scale with the frame)
  duration: 1
  theme: light

values:
  a: {normalize: [1, 2, 2]}
  v: [1.6, 0, 0]
  vperp: {perpendicular: v, axis: a}          # v - (a.v) a
  axvperp: {cross: [a, vperp]}                # a x v_perp
  vhat: {normalize: vperp}
  what: {normalize: axvperp}
  axis_tip: {scale: a, by: 1.5}
  # Figure 5's view (down a, v_perp to the right), turned 35deg so that a leans
  # towards the empty lower left of the picture.
  lean: {normalize: {add: [vhat, what]}}
  view: {normalize: {add: [{scale: a, by: {cos: 35deg}}, {scale: lean, by: {sin: 35deg}}]}}
  # right-angle marks, of two sizes so they nest instead of crowding the origin:
  # v_perp with a x v_perp (the larger, in the circle's plane), a with a x v_perp
  k: 0.38
  ks: 0.22
  m1: {scale: vhat, by: k}
  m2: {scale: what, by: k}
  m12: {add: [m1, m2]}
  m3: {scale: a, by: ks}
  m2s: {scale: what, by: ks}
  m23: {add: [m3, m2s]}

camera:
  look_along: {axis: view, right: vperp, distance: 7.6, target: [0.0, 0.0, 0.0]}
  fov: 30deg

objects:
  # the circle v_perp turns on, in the plane perpendicular to a
  - arc: {axis: a, start: vperp, angle: 2pi, color: gold, radius: 0.008, opacity: 0.5}
  - line: {from: m1, to: m12, radius: 0.008}
  - line: {from: m12, to: m2, radius: 0.008}
  - line: {from: m3, to: m23, radius: 0.008}
  - line: {from: m23, to: m2s, radius: 0.008}
  - arrow: {to: vperp, color: orange, radius: 0.032, label: "**v**_⊥", label_size: 34}
  - arrow: {to: axvperp, color: teal, radius: 0.032, label: "**a** × **v**_⊥", label_size: 34}
  - arrow: {to: axis_tip, color: red, radius: 0.034, label: "**a**", label_size: 34}

alt: "The view down the red axis a, tilted so that a can be seen: v⊥, in orange, and a × v⊥, in teal, have equal length and lie on a gold circle in the plane perpendicular to a. Right-angle marks show that a × v⊥ is perpendicular to both v⊥ and a."
