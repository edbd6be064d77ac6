bcse: 1
stages:
  src: {plugin: fixture.source}
program:
  - call: src.emit
  - if: flag
    else:
      - call: src.greet
result: {success: flag}
