bcse: 1
stages:
  src: {plugin: fixture.source}
program:
  - call: src
result: {success: flag}
