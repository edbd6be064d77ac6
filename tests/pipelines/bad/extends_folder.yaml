bcse: 1
extends: .
stages:
  src: {plugin: fixture.source}
