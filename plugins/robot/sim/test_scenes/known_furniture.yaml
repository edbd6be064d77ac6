# Test scene for robot_driver.sim: two equal posts floating where the camera can
# go, one declared known furniture (the driver plans against its model, as it
# does against the table) and one not (only a map could show it).
name: known_furniture
description: a known and an unknown post on either side of the observation pose
seed: 3
fps: 15
table:
  size: [0.7, 1.0, 0.04]
  position: [0.55, 0.0]
camera:
  position: [0.22, 0.0, 0.5]
  look_at: [0.4, 0.0, 0.0]
lights:
  - {type: ambient, intensity: 0.4}
  - {type: directional, direction: [0.3, 0.4, -1.0], intensity: 0.6}
occluders:
  - {name: post_known, type: box, size: [0.08, 0.08, 0.08], position: [0.3, 0.2, 0.4], known: true}
  - {name: post_unknown, type: box, size: [0.08, 0.08, 0.08], position: [0.3, -0.2, 0.4]}
objects:
  - {name: block, type: box, size: [0.05, 0.05, 0.06], position: [0.36, 0.0]}
queries:
  - {id: q_block, instruction: "the block", target: block, expect: visible}
