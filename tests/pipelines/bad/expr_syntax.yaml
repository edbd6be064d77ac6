bcse: 1
stages:
  src: {plugin: fixture.source}
program:
  - call: src.emit
  - if: (flag or value >)
    then:
      - call: src.greet
result: {success: flag}
