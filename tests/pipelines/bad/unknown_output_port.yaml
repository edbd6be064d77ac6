bcse: 1
stages:
  src: {plugin: fixture.source}
program:
  - call: src.emit
    out: {valu: v}
result: {success: flag}
