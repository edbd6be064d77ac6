bcse: 1
stages:
  src: {plugin: fixture.source}
  sc: {plugin: fixture.scale}
program:
  - call: src.greet
  - call: src.emit
  - call: sc.apply
    in: {x: text}
result: {success: flag}
