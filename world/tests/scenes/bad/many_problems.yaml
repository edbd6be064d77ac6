name: many_problems
camera: {position: [0.1, 0.0, 0.5]}
occluders:
  - {name: wall, type: wall, size: [0.02, 0.3], position: [0.6, 0.0]}
objects:
  - {name: ball, type: sphere, radius: -0.03, position: [0.5, 0.0]}
  - {name: ball, type: cylinder, radius: 0.03, height: 0.1, friction: 9, position: [0.4, 0.1]}
events:
  - {action: throw, object: ball}
  - {action: pick_and_place, object: wall, to: [0.5, 0.1]}
  - {action: move, object: ball}
queries:
  - {id: q1, instruction: "the ball", target: ball, expect: maybe}
