bcse: 1
stages:
  src: {plugin: fixture.source}
program:
  - call: src.emit
  - if: len(value) > 0
    then:
      - call: src.greet
result: {success: flag}
