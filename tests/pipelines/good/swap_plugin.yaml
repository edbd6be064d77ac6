# Replacing a stage's plugin drops the base's params for it.
extends: ablation.yaml
name: swapped
stages:
  src:
    plugin: fixture.source
    params: {value: -1.0}
