# An ablation in three lines: same program, one param changed.
extends: base.yaml
name: ablation
stages:
  double:
    params: {gain: -1.5}
