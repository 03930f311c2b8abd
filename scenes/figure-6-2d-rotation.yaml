# Figure 6 of the handout: two-dimensional rotation.
# The plane with its x and y axes, seen straight down z. The unit vector at
# angle theta from x is (cos theta, sin theta): dashed projections onto the
# axes mark its parts cos theta along x and sin theta along y.
cgem: 1

settings:
  size: [2400, 1800]          # print: 2400 px wide (type and lines scale with the frame)
  duration: 1
  theme: light

values:
  z: [0, 0, 1]
  theta: 40deg
  u: {rotate: [1, 0, 0], axis: z, angle: theta}   # the unit vector at angle theta
  cos_t: {cos: theta}
  sin_t: {sin: theta}
  cos_part: {scale: [1, 0, 0], by: cos_t}          # (cos theta, 0)
  sin_part: {scale: [0, 1, 0], by: sin_t}          # (0, sin theta)
  cos_mid: {scale: cos_part, by: 0.5}
  sin_mid: {scale: sin_part, by: 0.5}

camera:
  look_along: {axis: z, right: [1, 0, 0], distance: 4.3, target: [0.52, 0.5, 0]}
  fov: 30deg

objects:
  # the x and y axes of the plane (z points at the viewer and is left out)
  - arrow: {from: [-0.25, 0, 0], to: [1.35, 0, 0], color: gray, radius: 0.008, label: "*x*", label_size: 32}
  - arrow: {from: [0, -0.25, 0], to: [0, 1.3, 0], color: gray, radius: 0.008, label: "*y*", label_size: 32}
  # the unit circle, for the quarter turn the picture shows
  - arc: {axis: z, start: [1, 0, 0], angle: 90deg, color: gold, radius: 0.005, opacity: 0.6}
  # the parts of the unit vector on the axes, and the dashed projections
  - line: {from: [0, 0, 0], to: cos_part, color: orange, radius: 0.016}
  - line: {from: [0, 0, 0], to: sin_part, color: teal, radius: 0.016}
  - line: {from: u, to: cos_part, color: gray, dashed: true, radius: 0.006, dash: 0.045}
  - line: {from: u, to: sin_part, color: gray, dashed: true, radius: 0.006, dash: 0.045}
  - label: {at: cos_mid, text: "cos *θ*", color: orange, offset: [0, 30], size: 32}
  - label: {at: sin_mid, text: "sin *θ*", color: teal, offset: [-52, 0], size: 32}
  - angle: {axis: z, start: [1, 0, 0], angle: theta, radius: 0.28, tube: 0.008, color: black, label: "*θ*", label_size: 32}
  - arrow: {to: u, color: blue, radius: 0.02, label: "(cos *θ*, sin *θ*)", label_size: 30}

alt: "The x, y plane with a blue unit vector at angle θ from the x axis, its tip on the unit circle at (cos θ, sin θ). Dashed projections onto the axes mark its parts: cos θ along x, in orange, and sin θ along y, in teal."
