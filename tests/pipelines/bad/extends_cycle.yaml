bcse: 1
extends: helpers/cycle_partner.yaml
stages:
  src: {plugin: fixture.source}
program:
  - call: src.emit
result: {success: flag}
