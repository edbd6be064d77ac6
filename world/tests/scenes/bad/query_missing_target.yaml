name: query_missing_target
objects:
  - {name: red_mug, type: mug, radius: 0.04, height: 0.09, thickness: 0.006, position: [0.5, 0.0]}
queries:
  - {id: q1, instruction: "the red mug", target: red_mgu}
