# The small bench of the tests: 2 pipelines x 2 scenes (2 queries each) x 2 trials.
bcse: 1
name: small
pipelines: [search_a.yaml, search_b.yaml]
scenes: [scenes/table_a.yaml, scenes/table_b.yaml]
trials: 2
seed: 5
