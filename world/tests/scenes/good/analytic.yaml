# Used by the analytic rendering tests: a table and one sphere at a known pose.
name: analytic
table: {size: [2.0, 2.0, 0.04], position: [0.5, 0.0], material: {color: [128, 128, 128], texture: solid}}
camera: {position: [0.5, 0.0, 0.5], look_at: [0.5, 0.0, 0.0]}
lights: [{type: ambient, intensity: 1.0}]
objects:
  - {name: ball, type: sphere, radius: 0.05, position: [0.55, 0.05, 0.05], material: {color: [200, 50, 50], texture: solid}}
