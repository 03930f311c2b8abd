settings: {duration: 1}
objects:
  - arrw: {to: [1, 0, 0]}
  - "]0;owned": {}
