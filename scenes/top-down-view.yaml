# Animation 3 of the handout: the "top-down" view.
# From the oblique view the camera turns until it looks straight down a (a seen
# end-on, pointing at the viewer, marked ⊙) with v pointing to the right. Then
# R(v) turns off v by theta (fading in as it leaves v, which stays where it was),
# and the rotation looks like a rotation in 2D.
cgem: 1

settings:
  size: [1280, 720]
  fps: 30
  duration: 10         # 1 s hold, 3 s camera turn, 1 s hold, 4 s rotation, 1 s hold

values:
  a: {normalize: [1, 2, 2]}
  v: [1.6, 0, 0]
  theta:
    track:
      - [0, 0]
      - [5, 0]
      - [9, 2pi/3, ease-in-out]
  Rv: {rotate: v, axis: a, angle: theta}
  center: {parallel: v, axis: a}          # the circle's centre, on a
  radial: {perpendicular: v, axis: a}
  axis_tip: {scale: a, by: 2.0}
  axis_tail: {scale: a, by: -0.9}
  trace_in: {track: [[4.4, 0], [5, 1]]}  # the circle appears once the view is top-down
  turned_in: {track: [[5.25, 0], [5.9, 1]]}  # R(v) fades in as it turns off v

camera:
  keys:
    - {time: 0, orbit: {azimuth: -50deg, elevation: 20deg, distance: 7.2, target: center}}
    - {time: 1, orbit: {azimuth: -50deg, elevation: 20deg, distance: 7.2, target: center}}
    - {time: 4, look_along: {axis: a, right: v, distance: 7.4, target: center}, easing: ease-in-out}

objects:
  - axes: {length: 1.95, color: gray, radius: 0.009, opacity: 0.55}   # x reaches past v = 1.6 x
  - line: {from: axis_tail, to: axis_tip, color: red, dashed: true, radius: 0.006, opacity: 0.6}
  - arrow: {to: axis_tip, color: red, radius: 0.03, label: "**a**", offset: [-66, 12]}   # pinned: left of the ⊙, clear of v and R(v)
  # the circle the tip of v moves on, and the turn so far
  - arc: {center: center, axis: a, start: radial, angle: 2pi, color: gold, radius: 0.008, opacity: {scale: trace_in, by: 0.45}}
  - arc: {center: center, axis: a, start: radial, angle: theta, color: gold, radius: 0.016, opacity: trace_in}
  - angle: {center: center, axis: a, start: v, angle: theta, radius: 0.45, tube: 0.012, color: black, label: "*θ*", opacity: trace_in}
  - arrow: {id: Rv, to: Rv, color: purple, radius: 0.03, label: "R(**v**)", opacity: turned_in}
  - arrow: {id: v, to: v, color: blue, radius: 0.03, label: "**v**"}
  - text: {text: "looking straight down **a**", position: [48, 44], size: 30, color: [0.3, 0.3, 0.3], opacity: trace_in}

captions:
  - {at: [0, 1.5], text: "An oblique view of the red unit axis a, the blue vector v and the x, y, z axes."}
  - {at: [1.5, 4], text: "The camera turns until it looks straight down a, with v pointing to the right."}
  - {at: [4, 5.5], text: "Now a points at the viewer, seen end-on; the circle the tip of v moves on appears."}
  - {at: [5.5, 8.5], text: "R(v) turns off v by θ about a, its tip moving along the gold circle."}
  - {at: [8.5, 10], text: "Seen straight down a, the turn by θ = 120° looks just like a rotation in 2D."}
alt: "The camera turns from an oblique view until it looks straight down the red axis a, which is seen end-on pointing at the viewer, with the blue vector v pointing to the right. Then R(v) turns away from v by θ = 120° along a gold circle centred on a, and the rotation looks like an ordinary 2D rotation."
