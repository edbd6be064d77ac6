# Bodies written with z inside others where that is allowed: a ball in a basket,
# a cup turned over a cube, a box on a shelf's middle board.
name: containment
occluders:
  - {name: bin, type: basket, size: [0.14, 0.14, 0.08], thickness: 0.005, position: [0.45, -0.25, 0.04]}
  - {name: rack, type: shelf, size: [0.2, 0.3, 0.3], thickness: 0.01, levels: 2, position: [0.8, 0.25, 0.15]}
objects:
  - {name: ball, type: sphere, radius: 0.03, position: [0.45, -0.25, 0.035]}
  - {name: cube, type: box, size: [0.03, 0.03, 0.03], position: [0.5, 0.05, 0.015]}
  - {name: cover, type: cup, radius: 0.04, height: 0.08, thickness: 0.004, rpy: [180, 0, 0], position: [0.5, 0.05, 0.04]}
  - {name: book, type: box, size: [0.1, 0.15, 0.04], position: [0.8, 0.25, 0.17]}
events:
  - {action: take_out, object: ball, other: bin, to: [0.4, 0.1]}
