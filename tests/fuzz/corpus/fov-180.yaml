settings: {duration: 1}
camera: {orbit: {azimuth: 0, elevation: 0, distance: 5}, fov: 180deg}
objects:
  - arrow: {to: [1, 0, 0]}
