bcse: 1
stages:
  src: {plugin: fixture.source}
program:
  - call: src.emit
  - for: k
    in: range(3)
    budget: 3
    until: k
    do:
      - call: src.emit
result: {success: flag}
