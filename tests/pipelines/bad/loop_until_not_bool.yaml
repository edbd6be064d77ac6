bcse: 1
stages:
  src: {plugin: fixture.source}
program:
  - loop: search
    budget: 3
    until: value
    do:
      - call: src.emit
result: {success: flag}
