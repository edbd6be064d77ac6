# Ablation: views scored by uniform visibility over the hypotheses depth has not
# cleared (no belief weights); the posterior is still updated.
extends: ../beyondcse.yaml
name: no_belief_weights
stages:
  scorer:
    params: {belief_weights: false}
