bcse: 1
stages:
  src: {plugin: fixture.source}
  sc: {plugin: fixture.scale}
program:
  - call: src.emit
  - if: flag
    then:
      - call: sc.apply
        in: {x: value}
        out: {y: scaled}
  - call: sc.apply
    in: {x: scaled}
    out: {y: again}
result: {success: flag}
