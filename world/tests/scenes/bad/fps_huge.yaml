name: fps_huge
fps: 5000
objects:
  - name: ball
    type: sphere
    radius: 0.03
    position: [0.5, 0.0]
