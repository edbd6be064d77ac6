# Test scene for grasp_generator.antipodal: a can between close neighbours
name: clutter
seed: 1
fps: 15
table: {size: [0.7, 1.0, 0.04], position: [0.4, 0.0]}
camera: {position: [0.08, -0.1, 0.4], look_at: [0.36, 0, 0]}
objects:
  - {name: can, type: cylinder, radius: 0.03, height: 0.1, mass: 0.2, position: [0.36, 0.0], material: {color: [200, 40, 40], color2: [200, 120, 120], texture: stripes, scale: 0.02}}
  - {name: left_box, type: box, size: [0.04, 0.04, 0.08], mass: 0.2, position: [0.36, 0.062], material: {color: [40, 160, 60], color2: [20, 90, 30], texture: checker, scale: 0.01}}
  - {name: right_box, type: box, size: [0.04, 0.04, 0.08], mass: 0.2, position: [0.36, -0.062], material: {color: [40, 60, 160], color2: [20, 30, 90], texture: checker, scale: 0.01}}
  - {name: back_can, type: cylinder, radius: 0.025, height: 0.09, mass: 0.2, position: [0.42, 0.0], material: {color: [230, 230, 60], color2: [200, 200, 120], texture: stripes, scale: 0.02}}
queries:
  - {id: q, instruction: "the red can", target: can, expect: visible}
