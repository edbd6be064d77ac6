bcse: 1
stages:
  src: {plugin: fixture.source}
program:
  - loop: search
    budget: 0
    until: flag
    do:
      - call: src.emit
result: {success: flag}
