bcse: 1
stages:
  src: {plugin: fixture.source}
program:
  - call: src.emit
  - wait: 3
result: {success: flag}
