# Every step kind and expression form the program language has, on fixture stages.
bcse: 1
name: program_language
stages:
  src: {plugin: fixture.source, params: {value: 2.0}}
  sc: {plugin: fixture.scale, params: {gain: 0.5}}
  tsdf: {plugin: fixture.with_distances}
  probe: {plugin: fixture.distance_reader}
subprograms:
  halve:                           # own scope: sees x only
    in: {x: double}
    out: {y: double, small: bool}
    do:
      - call: sc.apply
      - set: {small: y < 0.1}
  probe_field:                     # the feature is traced through the input
    in: {field: double}
    out: {ok: bool}
    do:
      - call: probe.probe
program:
  - call: src.emit                 # value, flag
  - call: tsdf.make                # field (with signed distances)
  - run: probe_field
  - set: {steps: 0, x: value}
  - loop: shrink
    budget: 20
    until: small or steps >= 10
    do:
      - run: halve
        out: {y: x}
      - set: {steps: steps + 1}
      - if: "not (flag and ok) or -x > 0"
        then: [break]
  - set: {sum: 0}
  - for: k
    in: range(steps, 0, -1)
    budget: 20
    until: sum > 100
    do:
      - set: {sum: sum + k}
result:
  success: small and steps == 5 and sum == 15 and x <= 0.1 and not (x == 0)
  record: [steps, x, sum]
