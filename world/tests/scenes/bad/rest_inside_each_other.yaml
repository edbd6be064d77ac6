name: rest_inside_each_other
# Neither body has a z: the ball rests on the table; the box's centre and corners
# all miss the ball, so the box comes down on the table too, through the ball.
objects:
  - {name: ball, type: sphere, radius: 0.03, position: [0.5, 0.0]}
  - {name: crate, type: box, size: [0.2, 0.2, 0.1], position: [0.55, 0.05]}
  - {name: can, type: cylinder, radius: 0.03, height: 0.1, position: [0.5, 0.3]}
  - {name: lid, type: box, size: [0.08, 0.08, 0.01], position: [0.5, 0.3]}
