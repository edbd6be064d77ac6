name: unknown_type
objects:
  - name: kettle
    type: teapot
    position: [0.5, 0.0]
