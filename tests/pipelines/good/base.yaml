bcse: 1
name: base
description: A source scaled twice, in a loop and a branch.
stages:
  src:
    plugin: fixture.source
    params: {value: 2.0}
  double:
    plugin: fixture.scale
    params: {gain: 2.0, weights: [0.5, 1.5]}
program:
  - call: src.emit
  - loop: grow
    budget: 3
    until: flag
    do:
      - call: double.apply
        in: {x: value}
        out: {y: doubled}
  - if: flag
    then:
      - call: double.apply
        in: {x: doubled}
        out: {y: result}
    else:
      - call: src.emit
        out: {value: result, flag: unused}
result:
  success: flag
  record: [value, doubled, result]
