bcse: 2
stages:
  src: {plugin: fixture.source}
program:
  - call: src.emit
result: {success: flag}
