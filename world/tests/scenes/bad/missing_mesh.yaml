name: missing_mesh
objects:
  - name: duck
    type: mesh
    file: meshes/no_such_duck.obj
    position: [0.5, 0.0]
