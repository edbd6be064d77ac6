bcse: 1
stages:
  src: {plugin: fixture.source}
  sc: {plugin: fixture.scale}
subprograms:
  grow:
    in: {x: double}
    out: {y: double}
    do:
      - call: sc.apply
program:
  - call: src.emit
  - if: flag
    then:
      - call: sc.apply
        in: {x: value}
        out: {y: half}
  - run: grow
    in: {x: half}
result: {success: flag}
