bcse: 1
stages:
  src: {plugin: fixture.source}
program:
  - call: src.emit
  - if: 0 < value < 10
    then:
      - call: src.greet
result: {success: flag}
