bcse: 1
stages:
  src: {plugin: fixture.source}
  sc: {plugin: fixture.scale}
program:
  - call: sc.apply
    in: {x: value}
  - call: src.emit
result: {success: flag}
