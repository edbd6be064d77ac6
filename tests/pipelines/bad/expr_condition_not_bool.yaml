bcse: 1
stages:
  src: {plugin: fixture.source}
program:
  - call: src.emit
  - loop: grow
    budget: 3
    until: value + 1
    do:
      - call: src.emit
result: {success: flag}
