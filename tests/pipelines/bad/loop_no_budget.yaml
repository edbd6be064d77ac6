bcse: 1
stages:
  src: {plugin: fixture.source}
program:
  - loop: search
    until: flag
    do:
      - call: src.emit
result: {success: flag}
