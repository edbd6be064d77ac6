bcse: 1
stages:
  src: {plugin: fixture.source}
program:
  - call: src.emit
    out: {value: my-value}
result: {success: flag}
