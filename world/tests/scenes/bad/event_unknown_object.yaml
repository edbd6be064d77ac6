name: event_unknown_object
objects:
  - {name: ball, type: sphere, radius: 0.03, position: [0.5, 0.0]}
events:
  - {action: pick_and_place, object: ball, to: [0.6, 0.1]}
  - {action: pick_and_place, object: banana, to: [0.6, -0.1]}
