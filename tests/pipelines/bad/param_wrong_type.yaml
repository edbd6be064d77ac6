bcse: 1
stages:
  src:
    plugin: fixture.source
    params:
      value: fast
program:
  - call: src.emit
result: {success: flag}
