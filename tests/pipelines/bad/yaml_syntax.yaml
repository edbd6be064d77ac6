bcse: 1
stages:
  src: {plugin: fixture.source, params: {value: [1, 2}
program: []
