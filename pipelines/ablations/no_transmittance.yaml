# Ablation: sigma_t = 0, so T = 1 (no attenuation through unknown space).
extends: ../beyondcse.yaml
name: no_transmittance
stages:
  scorer:
    params: {transmittance: false}
