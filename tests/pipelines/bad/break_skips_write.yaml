bcse: 1
stages:
  src: {plugin: fixture.source}
  sc: {plugin: fixture.scale}
program:
  - call: src.emit
  - loop: grow
    budget: 3
    until: flag
    do:
      - if: not flag
        then: [break]
      - call: sc.apply
        in: {x: value}
        out: {y: grown}
  - call: sc.apply
    in: {x: grown}
result: {success: flag}
