bcse: 1
stages:
  src: {plugin: fixture.source}
subprograms:
  ping:
    out: {flag: bool}
    do:
      - run: pong
  pong:
    out: {flag: bool}
    do:
      - call: src.emit
      - if: not flag
        then:
          - run: ping
program:
  - run: ping
result: {success: flag}
