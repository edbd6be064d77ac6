# Test scene for grasp_generator.antipodal: one can on the table
name: single_cylinder
seed: 1
fps: 15
table: {size: [0.7, 1.0, 0.04], position: [0.4, 0.0]}
camera: {position: [0.08, -0.1, 0.4], look_at: [0.36, 0, 0]}
objects:
  - {name: can, type: cylinder, radius: 0.03, height: 0.1, mass: 0.2, position: [0.36, 0.0], material: {color: [200, 40, 40], color2: [200, 120, 120], texture: stripes, scale: 0.02}}
queries:
  - {id: q, instruction: "the can", target: can, expect: visible}
