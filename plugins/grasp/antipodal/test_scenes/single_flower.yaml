# Test scene for grasp_generator.antipodal: a flower, grasped by its stem
name: single_flower
seed: 1
fps: 15
table: {size: [0.7, 1.0, 0.04], position: [0.4, 0.0]}
camera: {position: [0.08, -0.1, 0.4], look_at: [0.36, 0, 0]}
objects:
  - {name: flower, type: flower, length: 0.2, radius: 0.025, mass: 0.05, position: [0.36, 0.0], yaw: 90, material: {color: [230, 80, 170], color2: [250, 220, 240], texture: dots, scale: 0.008}}
queries:
  - {id: q, instruction: "the flower by its stem", target: flower.stem, expect: visible}
