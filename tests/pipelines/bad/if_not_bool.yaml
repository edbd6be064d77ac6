bcse: 1
stages:
  src: {plugin: fixture.source}
program:
  - call: src.emit
  - if: value
    then:
      - call: src.greet
result: {success: flag}
