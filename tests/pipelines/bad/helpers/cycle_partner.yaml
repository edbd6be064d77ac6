# Not a test case itself: the other half of extends_cycle.yaml.
bcse: 1
extends: ../extends_cycle.yaml
