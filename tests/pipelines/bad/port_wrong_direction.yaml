bcse: 1
stages:
  src: {plugin: fixture.source}
  sc: {plugin: fixture.scale}
program:
  - call: src.emit
  - call: sc.apply
    in: {x: value, y: value}
result: {success: flag}
