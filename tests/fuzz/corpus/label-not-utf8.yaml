settings: {duration: 1}
objects:
  - label: {at: [0, 0, 0], text: "v¥"}
