# Test pipeline: video reasoning through reasoner.openai in the simulated world,
# the paper's grounding (crop, expanded crop, full image), the lift to p* and
# its score against the target's box. The endpoint is set by the test.
bcse: 1
name: openai_sim_reason
description: reasoner.openai in a simulated episode, scored by the target box.
stages:
  robot:
    plugin: robot_driver.sim
    params: {history_speed: 3.0, render_noise: false}
  reasoner:
    plugin: reasoner.openai
    params: {frames: 16, cache: use, timeout: 5, retries: 0}
  expand:
    plugin: video.expand_box
    params: {factor: 2.0}
  lift:
    plugin: std.lift
  localization:
    plugin: metric.localization
program:
  - call: robot.history
  - call: reasoner.record
  - call: reasoner.select
  - call: reasoner.locate
    in: {frame: initial}
  - call: reasoner.point
    in: {frame: initial, box: box}
  - if: not visible
    then:
      - if: found
        then:
          - call: expand.expand
            in: {box: box, frame: initial}
          - call: reasoner.point
            in: {frame: initial, box: expanded}
          - if: not visible
            then:
              - call: reasoner.point
                in: {frame: initial}
  - call: lift.lift
    in: {frame: initial}
  - call: localization.check
result:
  success: inside
  record: [events, target, cue, found, box, visible, pixel, point, valid, inside, distance]
