bcse: 1
stages:
  src: {plugin: fixture.source}
program:
  - loop: once
    budget: 2
    until: flag
    do:
      - call: src.emit
      - break
      - call: src.greet
result: {success: flag}
