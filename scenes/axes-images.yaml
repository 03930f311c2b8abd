# Animation 1 of the handout: the matrix from the images of the coordinate axes.
# x, y, z turn about the unit axis a by theta (0 -> 2pi/3), leaving faint ghosts;
# M_R's columns are R(x), R(y), R(z), in their colours, following theta. Step by
# step the handout's symbolic result appears beside the numbers: a × x, the
# first column R(x) of M_R, and the closed form of M_R.
cgem: 1

settings:
  size: [1280, 720]
  fps: 30
  duration: 9          # 1 s hold, 6 s turn (the formulas build up), 2 s hold

colors:
  rx: brown
  ry: olive
  rz: navy
  readout: [0.3, 0.3, 0.3]

values:
  a: {normalize: [1, 2, 2]}
  theta:
    track:
      - [0, 0]
      - [1, 0]
      - [7, 2pi/3, ease-in-out]
  Rx: {rotate: [1, 0, 0], axis: a, angle: theta}
  Ry: {rotate: [0, 1, 0], axis: a, angle: theta}
  Rz: {rotate: [0, 0, 1], axis: a, angle: theta}
  c: {cos: theta}
  s: {sin: theta}
  axis_tip: {scale: a, by: 1.85}
  axis_tail: {scale: a, by: -0.8}
  marker_start: {rotate: [1, 0, 0], axis: a, angle: 75deg}   # where the θ marker starts: its head is never end-on

# The view drifts a little during the turn (1-7 s), from azimuth -10deg,
# elevation 45deg to -24deg, 31deg: in the start hold x, y, z and in the end hold
# R(x), R(y), R(z) are all at least 45deg off the line of sight (none reads as a
# ball) and apart from a on screen. Mid-turn R(z) passes end-on (marked ⊙).
camera:
  orbit:
    azimuth: {track: [[1, -10deg], [7, -24deg, ease-in-out]]}
    elevation: {track: [[1, 45deg], [7, 31deg, ease-in-out]]}
    distance: 7.6
    target: [0.4, 0.1, 0.35]

objects:
  - axes: {length: 1.55, color: gray, radius: 0.008, opacity: 0.6}
  - line: {from: axis_tail, to: axis_tip, color: red, dashed: true, radius: 0.006, opacity: 0.6}
  - arrow: {to: axis_tip, color: red, radius: 0.03, label: "**a**"}
  # the turn, about a
  - angle: {center: {scale: a, by: 1.25}, axis: a, start: marker_start, angle: theta, radius: 0.4, tube: 0.012, color: black, label: "*θ*"}
  # where the axes started: the ghosts appear once the turn has moved the arrows off them
  - ghost: {of: x, time: 0, opacity: 0.25, show: [1.9, end], fade: 0.6}
  - ghost: {of: y, time: 0, opacity: 0.25, show: [1.9, end], fade: 0.6}
  - ghost: {of: z, time: 0, opacity: 0.25, show: [1.9, end], fade: 0.6}
  # the images of the axes
  - arrow: {id: x, to: Rx, color: rx, radius: 0.03, label: "R(*x*)"}
  - arrow: {id: y, to: Ry, color: ry, radius: 0.03, label: "R(*y*)"}
  - arrow: {id: z, to: Rz, color: rz, radius: 0.03, label: "R(*z*)"}
  # M_R, column by column
  - matrix: {columns: [Rx, Ry, Rz], colors: [rx, ry, rz], label: "**M**_R =", position: [-48, 44], anchor: top-right, size: 30}
  - text: {text: "*θ* = ${theta:deg}", position: [48, 44], size: 34}
  - text: {text: "col_*i*(**M**_R) = R(**e**_*i*)", position: [48, 96], size: 28, color: readout}
  - text: {text: "*c* = cos *θ* = ${c:.3}", position: [48, 136], size: 28, show: [4.1, end], fade: 0.5}
  - text: {text: "*s* = sin *θ* = ${s:.3}", position: [48, 176], size: 28, show: [4.1, end], fade: 0.5}
  # the handout's symbolic result, one step after another
  - text: {text: "**a** × *x* = (0, *a*_*z*, −*a*_*y*)", position: [48, -140], anchor: bottom-left, size: 28,
           show: [2.6, end], fade: 0.5}
  - text: {text: "R(*x*) = (*c* + (1 − *c*) *a*_*x*^2, (1 − *c*) *a*_*x* *a*_*y* + *s a*_*z*, (1 − *c*) *a*_*x* *a*_*z* − *s a*_*y*)",
           position: [48, -92], anchor: bottom-left, size: 28, color: rx, show: [4.1, end], fade: 0.5}
  - text: {text: "**M**_R = cos *θ* **I** + (1 − cos *θ*) **a** **a**^T + sin *θ* [**a**]_×", position: [48, -44], anchor: bottom-left, size: 28,
           show: [5.6, end], fade: 0.5}

captions:
  - {at: [0, 1.5], text: "The x, y, z axes and the red unit axis a = (1, 2, 2)/3; M_R is the identity."}
  - {at: [1.5, 3], text: "x, y, z turn about a by θ, leaving faint ghosts where they started."}
  - {at: [3, 4.5], text: "The columns of M_R, coloured like R(x), R(y), R(z), follow θ. Here a × x = (0, az, −ay)."}
  - {at: [4.5, 6], text: "With c = cos θ and s = sin θ, the first column R(x) is written out in a, c and s."}
  - {at: [6, 7.5], text: "The closed form: M_R = cos θ I + (1 − cos θ) a aᵀ + sin θ [a]×."}
  - {at: [7.5, 9], text: "At θ = ${theta:.0deg}, the columns of M_R are R(x), R(y) and R(z)."}
alt: "The x, y and z axes turn together about the red unit axis a = (1, 2, 2)/3 by θ from 0 to 120°, leaving faint ghosts where they started, and their images R(x), R(y), R(z) are the three columns of the matrix M_R shown beside them, whose numbers follow θ. Step by step the formulas a × x = (0, az, −ay), the first column R(x), and M_R = cos θ I + (1 − cos θ) a aᵀ + sin θ [a]× appear."
