settings: {duration: 1, size: [320, 180]}
values:
  R: {rotation: {axis: z, angle: 90deg}}
objects:
  - group: {id: g, objects: [{arrow: {to: [1, 0, 0], label: v}}, {arc: {axis: [0,0,1], start: [0.5,0,0], angle: 720deg}}, {line: {from: [0,0,0], to: [0,1,0], dashed: true, dash: 0.001}}]}
  - copy: {of: g, transform: R, labels: true}
  - label: {at: [0, 0, 1], text: "**v**_⊥ = ${R}", size: 80}
