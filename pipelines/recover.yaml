# Past-track recovery (the paper's Video Reasoning, hidden target), alone and
# scored: when Point finds no target in the initial view, the method's own
# sub-program `recover` (beyondcse.yaml, which this file extends) searches
# sampled past frames from recent to earlier, tracks each candidate pixel
# through the whole history at its full frame rate, rejects tracks still seen
# at the end, checks the rest with the appearance check (at the track's last
# sighting), keeps the first that passes and lifts its visible samples with
# valid depth into the base frame: the event track P = (q_1..q_m) that seeds
# active perception's belief. A target never seen gives no track and a uniform
# prior, said in the record. In simulation the reasoner is the oracle (errors
# off here) and P is scored against the target's last sighting: the last
# history frame where at least the oracle's minimum area of it shows.
extends: beyondcse.yaml
name: recover
description: Grounding in the initial view, else recovery of the hidden target's past 3D track P from the history.
stages:
  reasoner:
    params: {perfect: true}
  track_metric:
    plugin: metric.event_track
    params: {min_pixels: 100}           # the oracle's minimum area (its min_pixels)
  prior_seen:
    plugin: std.text
    params: {text: "target visible in the initial view: no past track needed"}
  prior_track:
    plugin: std.text
    params: {text: "event prior from the recovered past track P"}
  prior_uniform:
    plugin: std.text
    params: {text: "target never seen in the history: no track, uniform prior"}
program:
  - call: robot.history                 # video, initial
  - call: reasoner.record               # events
  - call: reasoner.select               # target, cue
  - call: reasoner.locate               # box, found
    in: {frame: initial}
  - call: reasoner.point                # Point in the crop ...
    in: {frame: initial, box: box}
  - if: not visible
    then:
      - if: found
        then:
          - call: expand.expand         # ... an expanded crop ...
            in: {box: box, frame: initial}
          - call: reasoner.point
            in: {frame: initial, box: expanded}
          - if: not visible             # ... the full image
            then:
              - call: reasoner.point
                in: {frame: initial}
  - if: visible
    then:
      - call: tracks.none
        out: {track: track, valid: recovered}
      - set: {from_frame: -1}
      - call: prior_seen.get
        out: {value: prior}
    else:
      - call: frames.stride             # step: as many past frames as the MLLM sees
        in: {video: video}
      - run: recover
        in: {video: video, target: target, step: step}
        out: {track: track, recovered: recovered, from_frame: from_frame}
      - if: recovered
        then:
          - call: prior_track.get
            out: {value: prior}
        else:
          - call: prior_uniform.get
            out: {value: prior}
  - call: track_metric.check            # track_error, target_seen (evaluation: reads truth)
    in: {video: video, track: track}
result:
  success: visible or (recovered and track_error < 0.03) or (not target_seen and not recovered)
  cause: prior
  record: [target, visible, recovered, from_frame, prior, track, track_error, target_seen]
