bcse: 1
stages:
  src: {plugin: fixture.source}
  sc:
    plugin: fixture.scale
    params:
      gian: 2.0
program:
  - call: src.emit
  - call: sc.apply
    in: {x: value}
result: {success: flag}
