bcse: 1
stages:
  src:
    plugin: fixture.source
    params:
      mode: loud
program:
  - call: src.emit
result: {success: flag}
