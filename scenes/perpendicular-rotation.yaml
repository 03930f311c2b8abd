# Animation 5 of the handout: rotating the perpendicular part.
# Near the top-down view: v_perp, a x v (perpendicular to a and v_perp, as long
# as v_perp), the circle of radius |v_perp|; as theta sweeps, R(v_perp) and its
# parts cos(theta) v_perp and sin(theta) (a x v), drawn as a parallelogram.
cgem: 1

settings:
  size: [1280, 720]
  fps: 30
  duration: 11

values:
  a: {normalize: [1, 2, 2]}
  v: [1.6, 0, 0]
  vperp: {perpendicular: v, axis: a}
  axv: {cross: [a, v]}                           # a x v = a x v_perp, |a x v| = |v_perp|
  theta:
    track:
      - [0, 0]
      - [3, 0]
      - [9.5, 2pi, ease-in-out]
  Rvperp: {rotate: vperp, axis: a, angle: theta}
  cos_t: {cos: theta}
  sin_t: {sin: theta}
  cos_part: {scale: vperp, by: cos_t}          # cos(theta) v_perp
  sin_part: {scale: axv, by: sin_t}            # sin(theta) (a x v); the parallelogram
                                               # closes on R(v_perp), computed separately
  axis_tip: {scale: a, by: 1.2}
  view_target: {scale: {normalize: vperp}, by: -0.85}   # keeps the circle right of the formulas
  appear: {track: [[0.4, 0], [1.4, 1]]}
  sweep: {track: [[2.6, 0], [3.2, 1]]}

camera:
  keys:
    - {time: 0, orbit: {azimuth: 35deg, elevation: 30deg, distance: 7.5, target: view_target}}
    - {time: 0.5, orbit: {azimuth: 35deg, elevation: 30deg, distance: 7.5, target: view_target}}
    - {time: 2.6, look_along: {axis: a, right: vperp, distance: 7.8, target: view_target}, easing: ease-in-out}

objects:
  - arrow: {to: axis_tip, color: red, radius: 0.03, label: "**a**"}
  - arc: {axis: a, start: vperp, angle: 2pi, color: gold, radius: 0.009, opacity: {scale: appear, by: 0.6}}
  - arc: {axis: a, start: vperp, angle: theta, color: gold, radius: 0.016, opacity: sweep}
  - arrow: {to: vperp, color: orange, radius: 0.028, label: "**v**_⊥", opacity: appear}
  - arrow: {to: axv, color: teal, radius: 0.028, label: "**a** × **v**", opacity: appear}
  # the parallelogram: cos(theta) v_perp along v_perp, then sin(theta) (a x v)
  - arrow: {to: cos_part, color: orange, radius: 0.02, opacity: {scale: sweep, by: 0.8}}
  - arrow: {from: cos_part, to: Rvperp, color: teal, radius: 0.02, opacity: {scale: sweep, by: 0.8}}
  - line: {from: [0, 0, 0], to: sin_part, color: teal, dashed: true, radius: 0.007, opacity: {scale: sweep, by: 0.7}}
  - line: {from: sin_part, to: Rvperp, color: orange, dashed: true, radius: 0.007, opacity: {scale: sweep, by: 0.7}}
  - angle: {axis: a, start: vperp, angle: theta, radius: 0.38, tube: 0.011, color: black, label: "*θ*", opacity: sweep}
  - arrow: {to: Rvperp, color: magenta, radius: 0.03, label: "R(**v**_⊥)", opacity: sweep}
  - text: {text: "R(**v**_⊥) = cos *θ* **v**_⊥ + sin *θ* (**a** × **v**)", position: [48, 44], size: 32, opacity: appear}
  - text: {text: "*θ* = ${theta:deg}    cos *θ* = ${cos_t:.3}    sin *θ* = ${sin_t:.3}", position: [48, 92], size: 24, color: gray, opacity: sweep}
