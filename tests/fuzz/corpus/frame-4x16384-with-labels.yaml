settings: {duration: 1, size: [4, 16384]}
objects:
  - label: {at: [0,0,0], text: "v"}
  - label: {at: [0,0,0], text: "hello world"}
