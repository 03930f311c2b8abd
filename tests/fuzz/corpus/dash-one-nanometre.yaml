settings: {duration: 1}
objects:
  - line: {from: [0,0,0], to: [1,0,0], dashed: true, dash: 1e-9}
