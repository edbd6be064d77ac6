# A fast bench pipeline: a seeded coin stands in for the sensor, views are counted.
bcse: 1
name: search_b
stages:
  robot: {plugin: fixture.query_list}
  hazard: {plugin: fixture.hazard}
  sensor: {plugin: std.chance, params: {p: 0.6}}
  counter: {plugin: std.counter, params: {limit: 5}}
program:
  - call: hazard.check
  - loop: search
    budget: 5
    until: found
    do:
      - call: counter.next
        out: {count: views, done: spent}
      - call: sensor.draw
        out: {hit: found}
result:
  success: found
  record: [views, found]
