name: query_missing_part
objects:
  - {name: red_mug, type: mug, radius: 0.04, height: 0.09, thickness: 0.006, position: [0.5, 0.0]}
queries:
  - {id: q1, instruction: "the stem of the mug", target: red_mug.stem}
