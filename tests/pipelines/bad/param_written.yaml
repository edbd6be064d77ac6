bcse: 1
params:
  view_budget: 4
stages:
  src: {plugin: fixture.source}
program:
  - call: src.emit
  - set: {view_budget: view_budget - 1}
result: {success: flag and view_budget > 0}
