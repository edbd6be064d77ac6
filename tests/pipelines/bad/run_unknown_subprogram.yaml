bcse: 1
stages:
  src: {plugin: fixture.source}
subprograms:
  look:
    out: {flag: bool}
    do:
      - call: src.emit
program:
  - run: lok
result: {success: flag}
