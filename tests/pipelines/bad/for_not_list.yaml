bcse: 1
stages:
  src: {plugin: fixture.source}
program:
  - call: src.emit
  - for: x
    in: value
    do:
      - call: src.greet
result: {success: flag}
