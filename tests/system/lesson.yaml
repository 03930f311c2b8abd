# The system tests' scene (tests/system/*_test.sh): 8 s at 480x360, so a part's render
# runs long enough to be caught and killed mid-way.
cgem: 1
settings: {size: [480, 360], fps: 30, duration: 8}
values:
  theta: {track: [[0, 0], [8, 720deg]]}
  Rv: {rotate: [1, 0.5, 0], axis: [0, 0, 1], angle: theta}
camera: {orbit: {azimuth: 30deg, elevation: 20deg, distance: 5}}
captions:
  - {at: [0, 8], text: "v turns about a"}
objects:
  - arrow: {to: Rv, color: red, radius: 0.05}
  - arrow: {to: [0, 0, 1.2], color: blue, radius: 0.04}
