# Animation 2 of the handout: the cone sweep.
# v sweeps out a cone about the unit axis a through a full turn; the tip of v
# traces a circle perpendicular to a, centred on a at (a.v) a.
cgem: 1

settings:
  size: [1280, 720]
  fps: 30
  duration: 8          # 1 s hold, 6 s sweep, 1 s hold

values:
  a: {normalize: [1, 2, 2]}          # the unit axis (1, 2, 2)/3
  v: [1.6, 0, 0]                     # the x axis, scaled for visibility
  theta:                             # the swept angle
    track:
      - [0, 0]
      - [1, 0]
      - [7, 2pi, ease-in-out]
  Rv: {rotate: v, axis: a, angle: theta}        # where v is now: M_R(a, theta) v
  center: {parallel: v, axis: a}                # (a.v) a, the circle's centre
  radial: {perpendicular: v, axis: a}           # v_perp, from the centre to the tip
  axis_tip: {scale: a, by: 2.3}
  axis_tail: {scale: a, by: -0.9}
  fade_in:                                      # cone and circle appear as the sweep starts
    track:
      - [0.6, 0]
      - [1.2, 1]
  label_in:                                     # the centre's label steps out while v sweeps over it
    track: [[0.6, 0], [1.2, 1], [3.4, 1], [3.6, 0], [4.2, 0], [4.5, 1]]

# The camera orbits about a (a points up the picture), 46deg above the plane of
# the circle, so the cone looks round, and about 45deg round from v's side, so
# v stands clearly apart from a in the start and end holds, and no coordinate
# axis is seen end-on. (Mid-sweep v passes once behind a and once along its
# dashed tail, quickly: no fixed view of a full turn avoids that.)
camera:
  orbit:
    about: a
    azimuth: {track: [[0, -45deg], [1, -45deg], [7, -32deg, ease-in-out]]}
    elevation: 46deg
    distance: 6.2
    target: {scale: a, by: 0.7}
  fov: 30deg

objects:
  - axes: {length: 1.9, color: gray}
  # the axis of rotation, always red, and its line through the origin
  - line: {from: axis_tail, to: axis_tip, color: red, dashed: true, radius: 0.006, opacity: 0.6}
  - arrow: {to: axis_tip, color: red, radius: 0.03, label: "**a**"}
  # a faint ghost of v where it started
  - arrow: {to: v, color: blue, radius: 0.022, opacity: 0.35}
  # the cone v sweeps, and the circle its tip traces, both growing with theta
  - cone: {axis: a, edge: v, angle: theta, color: blue, opacity: {scale: fade_in, by: 0.22}}
  - arc: {center: center, axis: a, start: radial, angle: theta, color: gold, radius: 0.016, opacity: fade_in}
  # the circle's centre on a, and its radius to the tip of v
  - point: {at: center, color: black, radius: 0.045, opacity: fade_in}
  - label: {text: "(**a**·**v**) **a**", at: center, size: 24, color: black, opacity: label_in}
  - line: {from: center, to: Rv, color: gold, dashed: true, radius: 0.007, opacity: fade_in}
  # v itself, turning about a: at angle theta it is R(v) = M_R(a, theta) v
  - arrow: {to: Rv, color: blue, radius: 0.03, label: "**v**"}

captions:
  - {at: [0, 1.5], text: "The red unit axis a and the blue vector v, the x axis scaled for visibility."}
  - {at: [1.5, 3.2], text: "v turns about a, sweeping out a translucent blue cone."}
  - {at: [3.2, 4.8], text: "The tip of v traces a gold circle perpendicular to a."}
  - {at: [4.8, 6.4], text: "The circle is centred on a at (a·v) a; a dashed radius runs to the tip of v."}
  - {at: [6.4, 8], text: "After a full turn v is back where it started, and the cone and circle are complete."}
alt: "The blue vector v (the x axis, scaled) makes one full turn about the red unit axis a, sweeping out a translucent cone. Its tip traces a gold circle perpendicular to a, centred on a at the point (a·v) a, which is marked with a dot."
