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
  - run: grow
result: {success: flag}
