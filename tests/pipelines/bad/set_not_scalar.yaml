bcse: 1
stages:
  src: {plugin: fixture.source}
program:
  - call: src.greet
  - set: {copy: text}
  - call: src.emit
result: {success: flag}
