name: unknown_key
objects:
  - name: ball
    type: sphere
    radius: 0.03
    frction: 0.5
    position: [0.5, 0.0]
