# Animation 1 of the handout: the matrix from the images of the coordinate axes.
# x, y, z turn about the unit axis a by theta (0 -> 2pi/3), leaving faint ghosts;
# M_R's columns are R(x), R(y), R(z), in their colours, following theta.
cgem: 1

settings:
  size: [1280, 720]
  fps: 30
  duration: 8          # 1 s hold, 6 s turn, 1 s hold

colors:
  rx: brown
  ry: olive
  rz: navy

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
  axis_tip: {scale: a, by: 2.1}
  axis_tail: {scale: a, by: -0.8}
  marker_start: [1, 0, 0]

camera:
  orbit:
    azimuth: {track: [[0, 18deg], [8, 34deg, ease-in-out]]}
    elevation: 20deg
    distance: 6.6
    target: [0.15, 0.35, 0.45]

objects:
  - axes: {length: 1.55, color: gray, radius: 0.008, opacity: 0.6}
  - line: {from: axis_tail, to: axis_tip, color: red, dashed: true, radius: 0.006, opacity: 0.6}
  - arrow: {to: axis_tip, color: red, radius: 0.03, label: "**a**"}
  # the turn, about a
  - angle: {center: {scale: a, by: 1.55}, axis: a, start: marker_start, angle: theta, radius: 0.32, tube: 0.012, color: red, label: "*θ*"}
  # where the axes started
  - ghost: {of: x, time: 0, opacity: 0.25}
  - ghost: {of: y, time: 0, opacity: 0.25}
  - ghost: {of: z, time: 0, opacity: 0.25}
  # the images of the axes
  - arrow: {id: x, to: Rx, color: rx, radius: 0.03, label: "R(*x*)"}
  - arrow: {id: y, to: Ry, color: ry, radius: 0.03, label: "R(*y*)"}
  - arrow: {id: z, to: Rz, color: rz, radius: 0.03, label: "R(*z*)"}
  # M_R, column by column
  - matrix: {columns: [Rx, Ry, Rz], colors: [rx, ry, rz], label: "**M**_R =", position: [-48, 44], anchor: top-right, size: 30}
  - text: {text: "θ = ${theta:deg}", position: [48, 44], size: 34}
  - text: {text: "col_*i*(**M**_R) = R(**e**_*i*)", position: [48, 96], size: 26, color: gray}
