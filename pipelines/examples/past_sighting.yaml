# Track recovery on the simulated robot: the reasoner points at the target in
# the past frames, newest first, until it sees it; `last_seen` is the index of
# that frame in the history video (what a tracker would start from), -1 if the
# target is never seen. The oracle reasoner reads ground truth masks.
bcse: 1
name: past_sighting
description: Walk the history video newest first until the oracle reasoner sees the target.
stages:
  robot:
    plugin: robot_driver.sim
  reasoner:
    plugin: reasoner.oracle
program:
  - call: robot.history                 # video, initial
  - call: reasoner.record               # events
  - call: reasoner.select               # target, cue
  - set: {last_seen: -1, visible: false, looked: 0}
  - for: frame
    in: video
    reverse: true
    index: k
    until: visible
    do:
      - call: reasoner.point            # pixel, visible
        in: {frame: frame}
      - set: {looked: looked + 1}
      - if: visible
        then:
          - set: {last_seen: k}
result:
  success: visible and last_seen >= 0 and looked <= len(video)
  record: [target, last_seen, looked]
