name: impossible_events
occluders:
  - {name: bin, type: basket, size: [0.12, 0.12, 0.08], thickness: 0.005, position: [0.45, -0.2]}
objects:
  - {name: ball, type: sphere, radius: 0.08, position: [0.55, 0.1]}
  - {name: cup, type: cup, radius: 0.01, height: 0.03, thickness: 0.002, position: [0.5, -0.05]}
  - {name: tray, type: box, size: [0.2, 0.15, 0.02], position: [0.7, -0.2]}
events:
  - {action: cover, object: cup, other: ball}
  - {action: put_into, object: tray, other: bin}
