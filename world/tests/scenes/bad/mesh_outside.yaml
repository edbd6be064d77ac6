name: mesh_outside
objects:
  - name: duck
    type: mesh
    file: ../../../../../../etc/duck.obj
    position: [0.5, 0.0]
  - name: goose
    type: mesh
    file: /tmp/goose.obj
    position: [0.4, 0.1]
  - name: swan
    type: mesh
    file: swan.fbx
    position: [0.3, -0.1]
