name: known_object
occluders:
  - {name: shelf, type: box, size: [0.1, 0.1, 0.1], position: [0.5, 0.2], known: yes please}
objects:
  - {name: ball, type: sphere, radius: 0.03, position: [0.5, 0.0], known: true}
