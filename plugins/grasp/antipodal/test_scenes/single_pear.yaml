# Test scene for grasp_generator.antipodal: the pear mesh
name: single_pear
seed: 1
fps: 15
table: {size: [0.7, 1.0, 0.04], position: [0.4, 0.0]}
camera: {position: [0.08, -0.1, 0.4], look_at: [0.36, 0, 0]}
objects:
  - {name: pear, type: mesh, file: meshes/pear.obj, mass: 0.18, position: [0.36, 0.0], material: {color: [190, 200, 60], color2: [120, 140, 30], texture: noise, scale: 0.01}}
queries:
  - {id: q, instruction: "the pear", target: pear, expect: visible}
