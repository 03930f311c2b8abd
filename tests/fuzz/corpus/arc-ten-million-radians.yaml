settings: {duration: 1}
objects:
  - arc: {axis: [0,0,1], start: [1,0,0], angle: 1e7}
