name: duplicate_key
objects:
  - name: ball
    type: sphere
    radius: 0.03
    radius: 0.3
    position: [0.5, 0.0]
