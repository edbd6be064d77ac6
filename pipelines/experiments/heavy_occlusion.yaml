# The paper's active-perception comparison (Table II): every pipeline on the four
# heavily occluded scenes S1-S4 (one query each), five trials per scene query.
# Schema: docs/bench.md. Run: bcse bench pipelines/experiments/heavy_occlusion.yaml
bcse: 1
name: heavy_occlusion
description: Method, baseline and ablations on the heavy-occlusion scenes S1-S4, 5 trials each.
pipelines:
  - ../beyondcse.yaml
  - ../baselines/breyer.yaml
  - ../ablations/no_belief_weights.yaml
  - ../ablations/no_transmittance.yaml
  - ../ablations/no_event_prior.yaml
scenes:
  - ../../scenes/heavy_occlusion/heavy_occlusion_1.yaml
  - ../../scenes/heavy_occlusion/heavy_occlusion_2.yaml
  - ../../scenes/heavy_occlusion/heavy_occlusion_3.yaml
  - ../../scenes/heavy_occlusion/heavy_occlusion_4.yaml
trials: 5
seed: 1
timeout: 300
