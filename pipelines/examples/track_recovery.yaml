# Track recovery as pipeline text: walk the past frames newest first and stop
# at the first one in which the target is seen (a seeded coin per frame stands
# in for the reasoner), keeping that frame's index for the tracker.
bcse: 1
name: track_recovery
description: Walk past frames newest first until the target is seen (std stages only).
stages:
  seen: {plugin: std.chance, params: {p: 0.2}}
program:
  - set: {frames: 12, frame: -1, recovered: false}
  - for: k
    in: range(frames - 1, -1, -1)
    budget: 96
    until: recovered
    do:
      - call: seen.draw
        out: {hit: recovered}
      - if: recovered
        then:
          - set: {frame: k}
result:
  success: recovered
  record: [recovered, frame]
