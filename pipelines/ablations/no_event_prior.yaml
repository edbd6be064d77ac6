# Ablation: uniform b_0 over Omega (the event history is not used for the belief).
extends: ../beyondcse.yaml
name: no_event_prior
stages:
  belief:
    plugin: belief.uniform
