# Test scene for robot_driver.sim: everything within the OMY-F3M's reach
# (objects 0.3 - 0.42 m in front of the base), one short event.
name: within_reach
description: a mug with its handle on +x and a block the person moves once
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
objects:
  - name: mug
    type: mug
    radius: 0.04
    height: 0.09
    thickness: 0.006
    position: [0.33, 0.12]
    yaw: 0
    mass: 0.25
    friction: 0.8
    material: {color: [200, 40, 40], color2: [240, 220, 210], texture: dots, scale: 0.015}
  - name: block
    type: box
    size: [0.05, 0.05, 0.06]
    position: [0.36, -0.2]
    mass: 0.2
    friction: 0.7
    material: {color: [40, 160, 60], color2: [20, 90, 30], texture: checker, scale: 0.01}
events:
  - {action: pick_and_place, object: block, to: [0.34, -0.12]}
queries:
  - id: q_handle
    instruction: "pick up the mug by its handle"
    target: mug.handle
    expect: visible
  - id: q_block
    instruction: "the object that was moved"
    target: block
    expect: visible
