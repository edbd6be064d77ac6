# Test scene for robot_driver.sim: within_reach.yaml plus a pillar (an occluder the
# driver does not know) that the tests move into the arm's path.
name: hidden_obstacle
description: within_reach plus a small block the tests move into the arm's path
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
  - name: pillar
    type: box
    size: [0.05, 0.05, 0.05]
    position: [0.25, -0.42]
    material: {color: [90, 90, 200], color2: [60, 60, 150], texture: checker, scale: 0.01}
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
