# The method with its map swapped for OctoMap: one line. OctoMap has no signed
# distance: a stage that declares it needs one (view_scorer.breyer_ig, the
# Breyer baseline's scorer) is refused by the validator with this backend.
bcse: 1
extends: ../beyondcse.yaml
name: beyondcse_octomap
stages:
  mapping:
    plugin: mapping.octomap
