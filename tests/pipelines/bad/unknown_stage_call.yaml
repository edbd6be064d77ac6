bcse: 1
stages:
  source: {plugin: fixture.source}
program:
  - call: sourse.emit
result: {success: flag}
