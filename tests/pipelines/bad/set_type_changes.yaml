bcse: 1
stages:
  src: {plugin: fixture.source}
program:
  - call: src.emit
  - set: {total: 0}
  - loop: add
    budget: 3
    until: total > 2
    do:
      - set: {total: total + value}
result: {success: flag}
