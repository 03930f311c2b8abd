settings: {duration: 1}
values:
  b0: &b0 [1,1,1]
  b1: &b1 {add: [*b0, *b0, *b0, *b0, *b0, *b0, *b0, *b0, *b0, *b0, *b0, *b0, *b0, *b0, *b0, *b0]}
  b2: &b2 {add: [*b1, *b1, *b1, *b1, *b1, *b1, *b1, *b1, *b1, *b1, *b1, *b1, *b1, *b1, *b1, *b1]}
  b3: &b3 {add: [*b2, *b2, *b2, *b2, *b2, *b2, *b2, *b2, *b2, *b2, *b2, *b2, *b2, *b2, *b2, *b2]}
  b4: &b4 {add: [*b3, *b3, *b3, *b3, *b3, *b3, *b3, *b3, *b3, *b3, *b3, *b3, *b3, *b3, *b3, *b3]}
  b5: &b5 {add: [*b4, *b4, *b4, *b4, *b4, *b4, *b4, *b4, *b4, *b4, *b4, *b4, *b4, *b4, *b4, *b4]}
  b6: &b6 {add: [*b5, *b5, *b5, *b5, *b5, *b5, *b5, *b5, *b5, *b5, *b5, *b5, *b5, *b5, *b5, *b5]}
objects:
  - arrow: {to: b6}
