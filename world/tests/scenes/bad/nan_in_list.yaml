name: nan_in_list
objects:
  - name: ball
    type: sphere
    radius: 0.03
    position: [0.5, .nan]
  - name: box
    type: box
    size: [0.05, .inf, 0.05]
    position: [0.4, 0.1]
