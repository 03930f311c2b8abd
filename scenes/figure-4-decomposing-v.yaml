# Figure 4 of the handout: decomposing v.
# v splits into v_par = (a.v) a along the unit axis a and v_perp = v - (a.v) a
# perpendicular to it; v_perp is drawn from the tip of v_par to the tip of v,
# and dashed guides complete the parallelogram v = v_par + v_perp.
cgem: 1

settings:
  size: [2400, 1800]          # print: 2400 px wide (type and lines scale with the frame)
  duration: 1
  theme: light

values:
  a: {normalize: [1, 2, 2]}
  v: [1.6, 0, 0]
  vpar: {parallel: v, axis: a}              # (a.v) a
  vperp: {perpendicular: v, axis: a}        # v - (a.v) a
  axis_tip: {scale: a, by: 1.7}
  # the right-angle mark at the tip of v_par
  k: 0.24
  mark_par: {subtract: [vpar, {scale: a, by: k}]}
  mark_perp: {add: [vpar, {scale: {normalize: vperp}, by: k}]}
  mark_corner: {add: [mark_par, {scale: {normalize: vperp}, by: k}]}
  # label anchors at the middles of v_par and v_perp
  vpar_mid: {scale: vpar, by: 0.5}
  vperp_mid: {add: [vpar, {scale: vperp, by: 0.5}]}

camera:
  # square on to the plane of a and v, a little from above
  orbit: {azimuth: -78deg, elevation: 34deg, distance: 5.6, target: [0.72, 0.22, 0.28]}
  fov: 30deg

objects:
  # a is drawn thin, so that v_par, thick, reads along it (no two shafts of one size on one line)
  - arrow: {to: axis_tip, color: red, radius: 0.02, label: "**a**", label_size: 34}
  # dashed guides completing the parallelogram
  - line: {from: [0, 0, 0], to: vperp, color: orange, dashed: true, radius: 0.008, opacity: 0.8}
  - line: {from: vperp, to: v, color: green, dashed: true, radius: 0.008, opacity: 0.8}
  # the right angle between v_par and v_perp
  - line: {from: mark_par, to: mark_corner, radius: 0.006}
  - line: {from: mark_corner, to: mark_perp, radius: 0.006}
  # v and its two parts
  - arrow: {to: vpar, color: green, radius: 0.04}
  - arrow: {from: vpar, to: v, color: orange, radius: 0.032}
  - arrow: {to: v, color: blue, radius: 0.032, label: "**v**", label_size: 34}
  # pinned: the automatic spots touch v_par's head, or put v_perp's name inside the
  # triangle, between v_perp and v
  - label: {at: vpar_mid, text: "**v**_∥", color: green, offset: [-44, 0], size: 34}
  - label: {at: vperp_mid, text: "**v**_⊥", color: orange, offset: [30, -24], size: 34}
  - text: {text: "**v** = **v**_∥ + **v**_⊥", position: [48, 40], size: 34}
  - text: {text: "**v**_∥ = (**a**·**v**) **a**,   **v**_⊥ = **v** − (**a**·**v**) **a**", position: [48, 92], size: 28, color: [0.3, 0.3, 0.3]}

alt: "The blue vector v split into v∥, in green along the red unit axis a, and v⊥, in orange, running from the tip of v∥ to the tip of v at a right angle to a. Dashed guides complete the parallelogram, showing v = v∥ + v⊥, with v∥ = (a·v) a and v⊥ = v − (a·v) a."
