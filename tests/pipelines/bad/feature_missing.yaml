bcse: 1
stages:
  mapper: {plugin: fixture.without_distances}
  scorer: {plugin: fixture.distance_reader}
program:
  - call: mapper.make
  - call: scorer.probe
    in: {field: field}
result: {success: ok}
