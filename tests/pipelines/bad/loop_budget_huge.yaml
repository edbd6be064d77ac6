bcse: 1
stages:
  src: {plugin: fixture.source}
program:
  - loop: search
    budget: 9223372036854775807
    until: flag
    do:
      - call: src.emit
result: {success: flag}
