bcse: 1
stages:
  src: {plugin: fixture.source}
  sc: {plugin: fixture.scale}
subprograms:
  maybe_grow:
    in: {x: double, go: bool}
    out: {y: double}
    do:
      - if: go
        then:
          - call: sc.apply
program:
  - call: src.emit
  - run: maybe_grow
    in: {x: value, go: flag}
result: {success: flag}
