# Test scene for grasp_generator.antipodal: one mug, grasped by its handle
name: single_mug
seed: 1
fps: 15
table: {size: [0.7, 1.0, 0.04], position: [0.4, 0.0]}
camera: {position: [0.08, -0.1, 0.4], look_at: [0.36, 0, 0]}
objects:
  - {name: mug, type: mug, radius: 0.04, height: 0.09, thickness: 0.006, mass: 0.25, friction: 0.8, position: [0.36, 0.0], yaw: -90, material: {color: [200, 40, 40], color2: [240, 220, 210], texture: dots, scale: 0.015}}
queries:
  - {id: q, instruction: "the mug by its handle", target: mug.handle, expect: visible}
