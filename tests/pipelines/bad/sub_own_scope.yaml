bcse: 1
stages:
  src: {plugin: fixture.source}
  sc: {plugin: fixture.scale}
subprograms:
  grow:
    out: {y: double}
    do:
      - call: sc.apply
        in: {x: value}
program:
  - call: src.emit
  - run: grow
result: {success: flag}
