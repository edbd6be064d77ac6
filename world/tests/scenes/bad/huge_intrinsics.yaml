name: huge_intrinsics
camera:
  position: [0.3, 0.0, 0.6]
  look_at: [0.5, 0.0, 0.0]
  intrinsics: {width: 100000, height: 100000}
objects:
  - name: ball
    type: sphere
    radius: 0.03
    position: [0.5, 0.0]
