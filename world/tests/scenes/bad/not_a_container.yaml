name: not_a_container
objects:
  - {name: ball, type: sphere, radius: 0.03, position: [0.5, 0.0]}
  - {name: block, type: box, size: [0.05, 0.05, 0.05], position: [0.4, 0.1]}
events:
  - {action: put_into, object: ball, other: block}
  - {action: cover, object: block, other: ball}
