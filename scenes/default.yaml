# Built-in demo scene: a person moves a mug, puts the pear into the basket, slides the flower,
# carries a block from the far side of the table behind the wall (seen in the history, hidden from
# the camera at the end: the search starts from where the history last saw it) and covers a
# ball with a cup. Every query target lies within reach of the arm (base at the origin):
# top-down grasps with pre-grasp and lift reach about 0.5 m; the camera pose is one the arm holds
# (bcse scene check --reach scenes/default.yaml).
name: default
description: demo tabletop with a mug, a cup, a pear, a flower, a ball, a block, a basket and a wall
seed: 1
fps: 15
table:
  size: [0.7, 1.0, 0.04]
  position: [0.43, 0.0]
camera:
  position: [0.08, -0.1, 0.4]
  look_at: [0.36, 0.0, 0.0]
lights:
  - {type: ambient, intensity: 0.35}
  - {type: directional, direction: [0.3, 0.4, -1.0], intensity: 0.6}
  - {type: point, position: [0.18, -0.4, 1.2], intensity: 0.25}
occluders:
  - name: basket
    type: basket
    size: [0.16, 0.2, 0.1]
    thickness: 0.008
    position: [0.60, 0.16]
    material: {color: [150, 110, 60], color2: [110, 75, 40], texture: checker, scale: 0.015}
  - name: wall
    type: wall
    size: [0.02, 0.16, 0.2]
    position: [0.32, -0.12]
    material: {color: [210, 210, 200], color2: [160, 160, 150], texture: noise, scale: 0.03}
objects:
  - name: red_mug
    type: mug
    radius: 0.04
    height: 0.09
    thickness: 0.006
    position: [0.22, 0.24]
    yaw: -90
    mass: 0.3
    friction: 0.8
    material: {color: [200, 40, 40], color2: [240, 220, 210], texture: dots, scale: 0.015}
  - name: blue_cup
    type: cup
    radius: 0.045
    height: 0.1
    thickness: 0.005
    position: [0.22, -0.06]
    mass: 0.2
    material: {color: [40, 70, 200], color2: [230, 230, 250], texture: stripes, scale: 0.02}
  - name: pear
    type: mesh
    file: meshes/pear.obj
    position: [0.26, 0.08]
    mass: 0.18
    material: {color: [190, 200, 60], color2: [120, 140, 30], texture: noise, scale: 0.01}
  - name: ball
    type: sphere
    radius: 0.028
    position: [0.25, -0.2]
    mass: 0.1
    material: {color: [240, 150, 30], color2: [120, 60, 10], texture: checker, scale: 0.012}
  - name: green_block
    type: box
    size: [0.05, 0.05, 0.05]
    position: [0.5, -0.02]
    yaw: 20
    mass: 0.12
    material: {color: [40, 160, 60], color2: [120, 180, 130], texture: checker, scale: 0.015}
  - name: flower
    type: flower
    length: 0.2
    radius: 0.025
    position: [0.46, 0.0]
    yaw: 90
    mass: 0.05
    material: {color: [230, 80, 170], color2: [250, 220, 240], texture: dots, scale: 0.008}
events:
  - {action: pick_and_place, object: red_mug, to: [0.38, 0.2]}
  - {action: put_into, object: pear, other: basket}
  - {action: move, object: flower, to: [0.32, 0.02], yaw: -90}
  - {action: pick_and_place, object: green_block, to: [0.425, -0.12]}
  - {action: cover, object: blue_cup, other: ball}
queries:
  - id: q_handle
    instruction: "pick up the mug by the handle of the mug that was moved first"
    target: red_mug.handle
    expect: visible
  - id: q_cup
    instruction: "the cup that covers the ball"
    target: blue_cup
    expect: visible
  - id: q_blossom
    instruction: "the blossom of the flower that was slid across the table"
    target: flower.blossom
    expect: visible
  - id: q_block
    instruction: "pick up the block that was moved last"
    target: green_block
    expect: hidden
