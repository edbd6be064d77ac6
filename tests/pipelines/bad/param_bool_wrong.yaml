bcse: 1
stages:
  src:
    plugin: fixture.source
    params: {fail: maybe}
program:
  - call: src.emit
result: {success: flag}
