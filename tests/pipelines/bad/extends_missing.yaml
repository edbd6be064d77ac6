bcse: 1
extends: no_such_base.yaml
stages:
  src: {plugin: fixture.source}
program:
  - call: src.emit
result: {success: flag}
