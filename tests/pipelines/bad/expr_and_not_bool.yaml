bcse: 1
stages:
  src: {plugin: fixture.source}
program:
  - call: src.emit
result:
  success: flag and not value
