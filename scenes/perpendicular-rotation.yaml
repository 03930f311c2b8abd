# Animation 5 of the handout: rotating the perpendicular part.
# First, from the side: v, its perpendicular part v_perp, and Fact 2: a x v_perp
# is a x v (the two cross products drawn, and seen to coincide). Then the camera
# turns to look straight down a: v_perp, a x v (perpendicular to a and v_perp,
# as long as v_perp), the circle of radius |v_perp|; as theta sweeps, R(v_perp)
# and its parts cos(theta) v_perp and sin(theta) (a x v), drawn as a parallelogram.
cgem: 1

settings:
  size: [1280, 720]
  fps: 30
  duration: 12

values:
  a: {normalize: [1, 2, 2]}
  v: [1.6, 0, 0]
  vpar: {parallel: v, axis: a}
  vperp: {perpendicular: v, axis: a}
  axv: {cross: [a, v]}                           # a x v, |a x v| = |v_perp|
  axvperp: {cross: [a, vperp]}                   # Fact 2: the same vector
  theta:
    track:
      - [0, 0]
      - [4.2, 0]
      - [10.5, 5pi/3, ease-in-out]               # nearly a full turn, ending where both parts show
  Rvperp: {rotate: vperp, axis: a, angle: theta}
  cos_t: {cos: theta}
  sin_t: {sin: theta}
  cos_part: {scale: vperp, by: cos_t}            # cos(theta) v_perp
  sin_part: {scale: axv, by: sin_t}              # sin(theta) (a x v); the parallelogram
                                                 # closes on R(v_perp), computed separately
  cos_mid: {scale: cos_part, by: 0.62}            # past the middle: clear of the angle mark
  sin_mid: {scale: sin_part, by: 0.5}               # on the side along a x v, the parallelogram's far side
  # 0 when the side is short (cos: under 0.58, by the crowded centre; sin: under 0.75),
  # 1 once it is long enough (opacities are clamped to 0..1)
  cos_named: {scale: {subtract: [{scale: {length: cos_part}, by: 6}, 3.5]}, by: sweep}
  sin_named: {scale: {subtract: [{scale: {length: sin_part}, by: 6}, 4.5]}, by: sweep}
  axis_tip: {scale: a, by: 1.2}
  fact2: {track: [[0.3, 0], [0.9, 1], [2.4, 1], [3.0, 0]]}     # v and a x v_perp, then gone
  fact2_grow: {track: [[0.6, 0], [1.6, 1]]}
  sweep: {track: [[4.45, 0], [4.95, 1]]}     # once R(v_perp) has left v_perp

camera:
  keys:
    # a up the picture, v_perp going right and a x v left (both away from the viewer), v between a and v_perp
    - {time: 0, orbit: {about: a, azimuth: -135deg, elevation: 20deg, distance: 8.4}}
    - {time: 2.6, orbit: {about: a, azimuth: -135deg, elevation: 20deg, distance: 8.4}}
    - {time: 4.2, look_along: {axis: a, right: vperp, distance: 8.4}, easing: ease-in-out}

objects:
  - arrow: {to: axis_tip, color: red, radius: 0.03, label: "**a**"}
  - arc: {axis: a, start: vperp, angle: 2pi, color: gold, radius: 0.009, opacity: 0.6}
  - arc: {axis: a, start: vperp, angle: theta, color: gold, radius: 0.016, opacity: sweep}
  # Fact 2, seen from the side: v, its parallel part's guide, and a x v_perp as a
  # pale sleeve growing over a x v, landing on the same tip.
  - arrow: {to: v, color: blue, radius: 0.024, label: "**v**", opacity: fact2}
  - line: {from: vpar, to: v, color: gray, dashed: true, radius: 0.006, opacity: fact2}
  - line: {from: [0, 0, 0], to: vpar, color: green, radius: 0.01, opacity: fact2}
  - arrow: {to: vperp, color: orange, radius: 0.028, label: "**v**_⊥"}
  # Thinner than R(v_perp), which passes over it at 90 degrees (R(v_perp) = a x v there).
  - arrow: {to: axv, color: teal, radius: 0.02, label: "**a** × **v**"}
  - arrow: {to: axvperp, color: teal, radius: 0.032, grow: fact2_grow, opacity: {scale: fact2, by: 0.4},
            label: "**a** × **v**_⊥", mark_end_on: false}
  - text: {text: "Fact 2:  **a** × **v**_⊥ = **a** × **v**  (the pale sleeve, computed from **v**_⊥, lands on **a** × **v**)",
           position: [40, -40], anchor: bottom-left, size: 24, color: [0.3, 0.3, 0.3], opacity: fact2}
  # the parallelogram: cos(theta) v_perp along v_perp, then sin(theta) (a x v)
  # Each part is named at the middle of its side, as a textbook labels a parallelogram.
  - arrow: {to: cos_part, color: orange, radius: 0.014, opacity: {scale: sweep, by: 0.85}}
  - arrow: {from: cos_part, to: Rvperp, color: teal, radius: 0.014, opacity: {scale: sweep, by: 0.85}}
  # A side too short to name loses its name (near 90 and 270 degrees for cos, 0 and 180 for sin).
  - label: {at: cos_mid, text: "cos *θ* **v**_⊥", size: 22, color: orange, opacity: cos_named}
  - label: {at: sin_mid, text: "sin *θ* (**a** × **v**)", size: 22, color: teal, opacity: sin_named}
  - line: {from: [0, 0, 0], to: sin_part, color: teal, dashed: true, radius: 0.007, opacity: {scale: sweep, by: 0.7}}
  - line: {from: sin_part, to: Rvperp, color: orange, dashed: true, radius: 0.007, opacity: {scale: sweep, by: 0.7}}
  - angle: {axis: a, start: vperp, angle: theta, radius: 0.3, tube: 0.011, color: black, label: "*θ*", opacity: sweep}
  - arrow: {to: Rvperp, color: magenta, radius: 0.03, label: "R(**v**_⊥)", opacity: sweep}
  - text: {text: "R(**v**_⊥) = cos *θ* **v**_⊥ + sin *θ* (**a** × **v**)", position: [40, 40], size: 32}
  - text: {text: "*θ* = ${theta:deg}    cos *θ* = ${cos_t:.3}    sin *θ* = ${sin_t:.3}", position: [40, -40],
           anchor: bottom-left, size: 24, color: [0.3, 0.3, 0.3], opacity: sweep}

captions:
  - {at: [0, 1.5], text: "Seen from the side: the red axis a, v⊥ in orange and a × v in teal."}
  - {at: [1.5, 3], text: "Fact 2: a × v⊥, grown as a pale sleeve, lands on a × v, so the two are equal."}
  - {at: [3, 4.5], text: "The camera turns to look straight down a; v⊥ lies on a circle of radius |v⊥|."}
  - {at: [4.5, 6.5], text: "R(v⊥) turns along the circle; cos θ v⊥ and sin θ (a × v) form a parallelogram."}
  - {at: [6.5, 8], text: "Past 90°, cos θ is negative, so the cos θ v⊥ side points opposite v⊥."}
  - {at: [8, 10.5], text: "Past 180°, sin θ is negative, so the sin θ (a × v) side points opposite a × v."}
  - {at: [10.5, 12], text: "At θ = ${theta:.0deg}, still R(v⊥) = cos θ v⊥ + sin θ (a × v)."}
alt: "First, seen from the side, a × v⊥ is shown to coincide with a × v. Then, looking straight down the red axis a, v⊥ and a × v lie at right angles and with equal length on a gold circle of radius |v⊥|, and as θ sweeps to 300°, R(v⊥) turns along the circle as the diagonal of a parallelogram with sides cos θ v⊥ and sin θ (a × v), showing R(v⊥) = cos θ v⊥ + sin θ (a × v)."
