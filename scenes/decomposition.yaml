# Animation 4 of the handout: decomposing v.
# v splits into v_par along a and v_perp perpendicular to it (dashed guides show
# v = v_par + v_perp). Then the rotation: v_par stays fixed, v_perp turns in the
# plane perpendicular to a, and R(v) = v_par + R(v_perp), drawn tip to tail,
# lands exactly where rotating v itself lands.
cgem: 1

settings:
  size: [1280, 720]
  fps: 30
  duration: 12

values:
  a: {normalize: [1, 2, 2]}
  v: [1.6, 0, 0]
  vpar: {parallel: v, axis: a}                # (a.v) a
  vperp: {perpendicular: v, axis: a}          # v - (a.v) a
  theta:
    track:
      - [0, 0]
      - [5.5, 0]
      - [10, 2pi/3, ease-in-out]
  Rvperp: {rotate: vperp, axis: a, angle: theta}
  Rv: {rotate: v, axis: a, angle: theta}      # rotating v itself...
  Rv_sum: {add: [vpar, Rvperp]}               # ...equals v_par + R(v_perp)
  gap: {length: {subtract: [Rv, Rv_sum]}}     # 0 up to rounding
  vperp_mid: {add: [vpar, {scale: vperp, by: 0.5}]}
  Rvperp_mid: {add: [vpar, {scale: Rvperp, by: 0.55}]}
  axis_tip: {scale: a, by: 2.1}
  axis_tail: {scale: a, by: -0.8}
  show_par: {track: [[1, 0], [2.2, 1]]}       # v_par grows along a
  show_perp: {track: [[2.4, 0], [3.6, 1]]}    # then v_perp, from the tip of v_par
  guides: {track: [[3.8, 0], [4.4, 1], [5.3, 1], [5.9, 0.35]]}
  turning: {track: [[5.2, 0], [5.8, 1]]}
  result: {track: [[10, 0], [10.6, 1]]}

camera:
  # Side-on to the plane of a and v for the split, then round towards a for the turn.
  keys:
    - {time: 0, orbit: {azimuth: -72deg, elevation: 30deg, distance: 6.2, target: [0.45, 0.3, 0.25]}}
    - {time: 4.8, orbit: {azimuth: -64deg, elevation: 30deg, distance: 6.2, target: [0.45, 0.3, 0.25]}}
    - {time: 6.5, orbit: {azimuth: 18deg, elevation: 36deg, distance: 6.4, target: [0.35, 0.4, 0.25]}}
    - {time: 12, orbit: {azimuth: 28deg, elevation: 36deg, distance: 6.4, target: [0.35, 0.4, 0.25]}}

objects:
  - axes: {length: 1.6, color: gray, radius: 0.009, opacity: 0.5}
  - line: {from: axis_tail, to: axis_tip, color: red, dashed: true, radius: 0.006, opacity: 0.6}
  - arrow: {to: axis_tip, color: red, radius: 0.03, label: "**a**"}
  # v, which fades to a ghost once the rotation starts
  - arrow: {id: v, to: v, color: blue, radius: 0.03, label: "**v**", opacity: {subtract: [1, {scale: turning, by: 0.7}]}}
  # the decomposition, v_perp drawn from the tip of v_par
  - arrow: {to: vpar, color: green, radius: 0.032, grow: show_par, label: "**v**_∥"}
  - arrow: {from: vpar, to: v, color: orange, radius: 0.03, grow: show_perp, opacity: {subtract: [1, {scale: turning, by: 0.75}]}}
  - label: {at: vperp_mid, text: "**v**_⊥", offset: [0, 26], color: orange, opacity: {subtract: [show_perp, turning]}}
  # dashed guides completing the parallelogram v = v_par + v_perp
  - line: {from: [0, 0, 0], to: vperp, color: orange, dashed: true, radius: 0.007, opacity: guides}
  - line: {from: vperp, to: v, color: green, dashed: true, radius: 0.007, opacity: guides}
  # the rotation: v_perp turns about a in the plane through the tip of v_par
  - arc: {center: vpar, axis: a, start: vperp, angle: theta, color: gold, radius: 0.014, opacity: turning}
  - angle: {center: vpar, axis: a, start: vperp, angle: theta, radius: 0.42, tube: 0.011, color: black, label: "*θ*", opacity: turning}
  - arrow: {from: vpar, to: Rv_sum, color: magenta, radius: 0.03, opacity: turning}
  - label: {at: Rvperp_mid, text: "R(**v**_⊥)", offset: [30, -22], color: magenta, opacity: turning}
  - arrow: {to: Rv, color: purple, radius: 0.03, label: "R(**v**)", opacity: turning}
  - text: {text: "**v** = **v**_∥ + **v**_⊥", position: [48, 44], size: 32, opacity: {subtract: [show_perp, turning]}}
  - text: {text: "R(**v**) = **v**_∥ + R(**v**_⊥)", position: [48, 44], size: 32, opacity: turning}
  - text: {text: "|R(**v**) − (**v**_∥ + R(**v**_⊥))| = ${gap:.3}", position: [48, 92], size: 24, color: gray, opacity: result}
