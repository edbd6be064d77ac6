bcse: 1
stagse:
  src: {plugin: fixture.source}
program:
  - call: src.emit
result: {success: flag}
