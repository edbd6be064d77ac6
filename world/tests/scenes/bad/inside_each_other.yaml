name: inside_each_other
objects:
  - {name: block, type: box, size: [0.06, 0.06, 0.06], position: [0.5, 0.0, 0.03]}
  - {name: ball, type: sphere, radius: 0.03, position: [0.51, 0.0, 0.03]}
  - {name: can, type: cylinder, radius: 0.03, height: 0.1, position: [0.5, 0.2, 0.05]}
