bcse: 1
stages:
  src: {plugin: fixture.source}
subprograms:
  check:
    in: {x: Doubel}
    out: {flag: bool}
    do:
      - call: src.emit
program:
  - call: src.emit
  - run: check
    in: {x: value}
result: {success: flag}
