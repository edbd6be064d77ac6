bcse: 1
stages:
  src: {plugin: fixture.source}
  src: {plugin: fixture.scale}
program:
  - call: src.emit
result: {success: flag}
