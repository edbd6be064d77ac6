bcse: 1
stages:
  src: {plugin: fixture.source}
program:
  - call: src.emit
  - if: flag and valeu > 1
    then:
      - call: src.greet
result: {success: flag}
