# Test scene for grasp_generator.antipodal: one box on the table
name: single_box
seed: 1
fps: 15
table: {size: [0.7, 1.0, 0.04], position: [0.4, 0.0]}
camera: {position: [0.08, -0.1, 0.4], look_at: [0.36, 0, 0]}
objects:
  - {name: block, type: box, size: [0.05, 0.06, 0.07], mass: 0.2, friction: 0.8, position: [0.36, 0.02], yaw: 20, material: {color: [40, 160, 60], color2: [20, 90, 30], texture: checker, scale: 0.01}}
queries:
  - {id: q, instruction: "the box", target: block, expect: visible}
