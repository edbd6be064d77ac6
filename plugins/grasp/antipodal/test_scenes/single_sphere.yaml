# Test scene for grasp_generator.antipodal: one ball on the table
name: single_sphere
seed: 1
fps: 15
table: {size: [0.7, 1.0, 0.04], position: [0.4, 0.0]}
camera: {position: [0.08, -0.1, 0.4], look_at: [0.36, 0, 0]}
objects:
  - {name: ball, type: sphere, radius: 0.028, mass: 0.1, position: [0.36, 0.0], material: {color: [240, 150, 30], color2: [120, 60, 10], texture: checker, scale: 0.012}}
queries:
  - {id: q, instruction: "the ball", target: ball, expect: visible}
