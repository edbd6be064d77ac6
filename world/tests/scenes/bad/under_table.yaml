name: under_table
objects:
  - {name: block, type: box, size: [0.05, 0.05, 0.05], position: [0.5, 0.0, -0.01]}
  - {name: ball, type: sphere, radius: 0.03, position: [0.5, 0.2, 0.028]}
