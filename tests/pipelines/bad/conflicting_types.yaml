bcse: 1
stages:
  src: {plugin: fixture.source}
program:
  - call: src.emit
  - call: src.greet
    out: {text: value}
result: {success: flag}
