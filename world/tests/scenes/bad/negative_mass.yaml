name: negative_mass
objects:
  - name: ball
    type: sphere
    radius: 0.03
    mass: -0.2
    position: [0.5, 0.0]
