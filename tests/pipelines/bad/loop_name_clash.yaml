bcse: 1
stages:
  src: {plugin: fixture.source}
program:
  - loop: src
    budget: 3
    until: flag
    do:
      - call: src.emit
result: {success: flag}
