settings: {duration: 1}
values:
  big: 1e300
  v: {scale: [1e300, 0, 0], by: big}
objects:
  - arrow: {to: v}
