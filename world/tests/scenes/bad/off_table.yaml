name: off_table
table: {size: [0.8, 1.2, 0.04], position: [0.55, 0.0]}
occluders:
  - {name: far_wall, type: wall, size: [0.02, 0.3, 0.2], position: [0.55, 0.9]}
objects:
  - {name: ball, type: sphere, radius: 0.03, position: [1.2, 0.0]}
  - {name: cup, type: cup, radius: 0.04, height: 0.1, thickness: 0.004, position: [0.5, 0.1]}
