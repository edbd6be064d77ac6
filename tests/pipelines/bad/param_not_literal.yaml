bcse: 1
params:
  view_budget: 4 + 4
stages:
  src: {plugin: fixture.source}
program:
  - call: src.emit
result: {success: flag}
