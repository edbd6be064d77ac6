bcse: 1
stages:
  src: {plugin: fixture.source}
program:
  - call: src.emitt
result: {success: flag}
