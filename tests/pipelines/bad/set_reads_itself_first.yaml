bcse: 1
stages:
  src: {plugin: fixture.source}
program:
  - call: src.emit
  - set: {views: views + 1}
result: {success: flag}
