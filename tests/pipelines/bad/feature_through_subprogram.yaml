bcse: 1
stages:
  mapper: {plugin: fixture.without_distances}
  scorer: {plugin: fixture.distance_reader}
subprograms:
  score:
    in: {field: double}
    out: {ok: bool}
    do:
      - call: scorer.probe
program:
  - call: mapper.make
    out: {field: grid}
  - run: score
    in: {field: grid}
result: {success: ok}
