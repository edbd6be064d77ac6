bcse: 1
stages:
  src: {plugin: fixture.source}
program:
  - call: src.emit
  - for: k
    in: range(0, 10)
    do:
      - call: src.greet
result: {success: flag}
