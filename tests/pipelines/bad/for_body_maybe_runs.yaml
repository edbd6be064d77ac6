bcse: 1
stages:
  src: {plugin: fixture.source}
  sc: {plugin: fixture.scale}
program:
  - call: src.emit
  - for: k
    in: range(3)
    budget: 3
    do:
      - call: sc.apply
        in: {x: value}
        out: {y: scaled}
  - call: sc.apply
    in: {x: scaled}
result: {success: flag}
