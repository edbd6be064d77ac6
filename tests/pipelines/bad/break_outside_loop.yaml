bcse: 1
stages:
  src: {plugin: fixture.source}
program:
  - call: src.emit
  - if: flag
    then:
      - break
result: {success: flag}
