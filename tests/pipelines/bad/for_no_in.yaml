bcse: 1
stages:
  src: {plugin: fixture.source}
program:
  - call: src.emit
  - for: k
    budget: 10
    do:
      - call: src.greet
result: {success: flag}
