bcse: 1
stages:
  src: {plugin: fixture.source}
result: {success: flag}
