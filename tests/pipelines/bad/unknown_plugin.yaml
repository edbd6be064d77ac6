bcse: 1
stages:
  sc:
    plugin: fixture.scael
program:
  - call: sc.apply
    in: {x: one}
result: {success: ok}
