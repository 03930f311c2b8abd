# Animation 4 of the handout: decomposing v.
# v splits into v_par = (a.v) a along a and v_perp = v - (a.v) a perpendicular to
# it (dashed guides show v = v_par + v_perp). Then, one step at a time: the camera
# turns to look across a (a upright, the plane perpendicular to a seen from a
# little above), the rotation's formula appears, and v_perp turns by theta in
# that plane while v_par stays fixed: R(v) = v_par + R(v_perp), drawn tip to tail,
# lands exactly where rotating v itself lands. Last, the two formulas combine.
#
# Timeline, one change at a time: 0-1 s hold; 1-2.2 v_par grows (its formula fades
# in); 2.6-3.8 v_perp (its formula); 4.2-4.7 the guides and v = v_par + v_perp, held
# to 6.7; 6.7-7.2 guides, axes and that headline leave; 7.4-9.4 the camera turns,
# alone; 9.5-10 R(v) = v_par + R(v_perp) fades in (another line); 10-10.8 v and
# v_perp thin to ghosts, R(v) and R(v_perp) fade in over them; 10.9-14.9 theta
# 0 -> 120 deg; 14.9-15.4 the labels come back; 15.5 the combined formula, 15.9 the
# check; 16.4-18.5 end hold.
cgem: 1

settings:
  size: [1280, 720]
  fps: 30
  duration: 18.5

values:
  a: {normalize: [1, 2, 2]}
  v: [1.6, 0, 0]
  vpar: {parallel: v, axis: a}                # (a.v) a
  vperp: {perpendicular: v, axis: a}          # v - (a.v) a
  theta:
    track:
      - [0, 0]
      - [10.9, 0]
      - [14.9, 2pi/3, ease-in-out]
  Rvperp: {rotate: vperp, axis: a, angle: theta}
  Rv: {rotate: v, axis: a, angle: theta}      # rotating v itself...
  Rv_sum: {add: [vpar, Rvperp]}               # ...equals v_par + R(v_perp)
  gap: {length: {subtract: [Rv, Rv_sum]}}     # 0 up to rounding
  vpar_mid: {scale: vpar, by: 0.5}
  vpar_high: {scale: vpar, by: 0.7}
  vperp_mid: {add: [vpar, {scale: vperp, by: 0.5}]}
  Rvperp_mid: {add: [vpar, {scale: Rvperp, by: 0.75}]}
  axis_tip: {scale: a, by: 2.1}
  view_end: {scale: a, by: 0.75}             # the end view's target, on a
  axis_tail: {scale: a, by: -0.6}
  show_par: {track: [[1, 0], [2.2, 1]]}       # v_par grows along a
  show_perp: {track: [[2.6, 0], [3.8, 1]]}    # then v_perp, from the tip of v_par
  guides: {track: [[4.2, 0], [4.7, 1], [6.7, 1], [7.2, 0]]}
  guides_out: {track: [[6.7, 1], [7.2, 0]]}   # the coordinate axes leave with the guides
  # v and v_perp thin to ghosts, then R(v) and R(v_perp) fade in over them
  thinning: {track: [[10, 0], [10.4, 1]]}
  v_radius: {subtract: [0.03, {scale: thinning, by: 0.014}]}
  v_opacity: {subtract: [1, {scale: thinning, by: 0.5}]}
  # their labels step aside while R(v) sweeps over them, and come back at the end
  v_label_opacity: {track: [[10.4, 1], [10.8, 0], [14.9, 0], [15.4, 0.85]]}
  vpar_label_end: {track: [[8.6, 0], [9.0, 1], [10.4, 1], [10.8, 0], [14.9, 0], [15.4, 1]]}
  turning: {track: [[10.4, 0], [10.8, 1]]}

camera:
  # Side-on to the plane of a and v for the split; then (alone, 7.4-9.4 s) round to
  # an orbit about a: a upright and side-on (62 deg from the line of sight), the
  # plane of the turn seen from 28 deg above, looking along the bisector of the
  # turn (azimuth 60 deg, from behind), so v_perp and R(v_perp) show alike, to the
  # two sides of a, and the arc of theta passes behind a, clear of v_par.
  keys:
    - {time: 0, orbit: {azimuth: -76deg, elevation: 40deg, distance: 6.0, target: [0.45, 0.25, 0.3]}}
    - {time: 7.4, orbit: {azimuth: -76deg, elevation: 40deg, distance: 6.0, target: [0.45, 0.25, 0.3]}}
    - {time: 9.4, orbit: {about: a, azimuth: -120deg, elevation: 28deg, distance: 6.7, target: view_end}, easing: ease-in-out}

objects:
  - axes: {length: 1.6, color: gray, radius: 0.009, label_size: 28, opacity: {scale: guides_out, by: 0.8}}
  - line: {from: axis_tail, to: axis_tip, color: red, dashed: true, radius: 0.006, opacity: 0.6}
  # a is drawn thin, so that v_par, thick, reads along it
  - arrow: {to: axis_tip, color: red, radius: 0.018, label: "**a**"}
  - arrow: {to: vpar, color: green, radius: 0.04, grow: show_par}
  # pinned beside v_par, where the automatic spot would touch its head or the shafts
  # beside it: to its right in the split, to its left in the end view (it leaves with
  # the guides, comes back late in the camera's turn, and steps aside, as the labels
  # of v and v_perp do, while R(v) sweeps past it)
  - label: {at: vpar_mid, text: "**v**_∥", color: green, offset: [32, 4], opacity: show_par, show: [0, 7.3], fade: 0.4}
  - label: {at: vpar_high, text: "**v**_∥", color: green, offset: [-44, 0], opacity: vpar_label_end}
  # v and v_perp, which thin to ghosts once the rotation starts
  - arrow: {to: v, color: blue, radius: v_radius, opacity: v_opacity}
  - label: {at: v, text: "**v**", color: blue, opacity: v_label_opacity}
  - arrow: {from: vpar, to: v, color: orange, radius: v_radius, grow: show_perp, opacity: v_opacity}
  - label: {at: vperp_mid, text: "**v**_⊥", color: orange, opacity: {scale: show_perp, by: v_label_opacity}}
  # dashed guides completing the parallelogram v = v_par + v_perp
  - line: {from: [0, 0, 0], to: vperp, color: orange, dashed: true, radius: 0.007, opacity: guides}
  - line: {from: vperp, to: v, color: green, dashed: true, radius: 0.007, opacity: guides}
  # the rotation: v_perp turns about a in the plane through the tip of v_par
  - arc: {center: vpar, axis: a, start: vperp, angle: theta, color: gold, radius: 0.014, opacity: turning}
  - angle: {center: vpar, axis: a, start: vperp, angle: theta, radius: 0.6, tube: 0.011, color: black, label: "*θ*", opacity: turning}
  - arrow: {from: vpar, to: Rv_sum, color: magenta, radius: 0.03, opacity: turning}
  - label: {at: Rvperp_mid, text: "R(**v**_⊥)", color: magenta, opacity: turning}
  - arrow: {to: Rv, color: purple, radius: 0.03, label: "R(**v**)", opacity: turning}
  # the formulas, each in its own place; the headline of the split leaves before the
  # headline of the rotation comes
  - text: {text: "**v**_∥ = (**a**·**v**) **a**", position: [44, 34], size: 28, show: [1.4, end], fade: 0.5}
  - text: {text: "**v**_⊥ = **v** − (**a**·**v**) **a**", position: [44, 78], size: 28, show: [3.0, end], fade: 0.5}
  - text: {text: "**v** = **v**_∥ + **v**_⊥", position: [44, 122], size: 28, show: [4.3, 7.2], fade: 0.5}
  - text: {text: "R(**v**) = **v**_∥ + R(**v**_⊥)", position: [44, 122], size: 28, show: [9.5, end], fade: 0.5}
  - text: {text: "*θ* = ${theta:.0deg}", position: [-44, 34], anchor: top-right, size: 28, color: black, show: [10.4, end], fade: 0.5}
  - text: {text: "R(**v**) = (**a**·**v**) **a** + cos *θ* (**v** − (**a**·**v**) **a**) + sin *θ* (**a** × **v**)",
           position: [44, -78], anchor: bottom-left, size: 26, show: [15.5, end], fade: 0.5}
  - text: {text: "|R(**v**) − (**v**_∥ + R(**v**_⊥))| = ${gap:.3}", position: [44, -36], anchor: bottom-left, size: 24,
           color: [0.3, 0.3, 0.3], show: [15.9, end], fade: 0.5}

captions:
  - {at: [0, 1.5], text: "The red unit axis a, the blue vector v and the x, y, z axes."}
  - {at: [1.5, 3], text: "v∥ = (a·v) a, the part of v along a, grows in green along a."}
  - {at: [3, 4.5], text: "v⊥ = v − (a·v) a, in orange, runs from the tip of v∥ to the tip of v."}
  - {at: [4.5, 6.7], text: "Dashed guides complete the parallelogram: v = v∥ + v⊥."}
  - {at: [6.7, 9.4], text: "The guides and axes leave; the camera turns to look across a, with a upright."}
  - {at: [9.4, 10.9], text: "R(v) = v∥ + R(v⊥). v and v⊥ fade to ghosts as R(v) and R(v⊥) appear."}
  - {at: [10.9, 13], text: "v⊥ turns by θ in the plane perpendicular to a, while v∥ stays fixed."}
  - {at: [13, 15.4], text: "v∥ + R(v⊥), drawn tip to tail, lands exactly on R(v), where v itself turns to."}
  - {at: [15.4, 16.9], text: "Together: R(v) = (a·v) a + cos θ (v − (a·v) a) + sin θ (a × v)."}
  - {at: [16.9, 18.5], text: "Check: R(v) and v∥ + R(v⊥) differ by ${gap:.3} at θ = ${theta:.0deg}."}
alt: "The blue vector v is split into v∥ = (a·v) a, in green along the red unit axis a, and v⊥ = v − (a·v) a, in orange, perpendicular to a; dashed guides show v = v∥ + v⊥. After the camera turns, v⊥ rotates by θ = 120° in the plane perpendicular to a while v∥ stays fixed, and R(v) = v∥ + R(v⊥), drawn tip to tail, lands exactly where rotating v itself lands."
