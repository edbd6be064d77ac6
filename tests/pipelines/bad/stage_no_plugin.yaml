bcse: 1
stages:
  src:
    params: {value: 2}
program:
  - call: src.emit
result: {success: flag}
