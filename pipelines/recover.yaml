# Past-track recovery (the paper's Video Reasoning, hidden target): when Point
# finds no target in the initial view, the sub-program `recover` searches
# sampled past frames from recent to earlier, tracks each candidate pixel
# through the whole history at its full frame rate, rejects tracks still seen
# at the end, checks the rest with the appearance check (at the track's last
# sighting), keeps the first that passes and lifts its visible samples with
# valid depth into the base frame: the event track P = (q_1..q_m) that seeds
# active perception's belief. A target never seen gives no track and a uniform
# prior, said in the record. In simulation the reasoner is the oracle (errors
# off here) and P is scored against the target's last sighting.
bcse: 1
name: recover
description: Grounding in the initial view, else recovery of the hidden target's past 3D track P from the history.
stages:
  robot:
    plugin: robot_driver.sim
  reasoner:
    plugin: reasoner.oracle
    params: {miss_rate: 0.0, pixel_noise: 0.0}
  tracker:
    plugin: tracker.lk
  expand:
    plugin: video.expand_box
    params: {factor: 2.0}
  frames:
    plugin: video.frame_at
  tracks:
    plugin: video.tracks
  track_metric:
    plugin: metric.event_track
  prior_seen:
    plugin: std.text
    params: {text: "target visible in the initial view: no past track needed"}
  prior_track:
    plugin: std.text
    params: {text: "event prior from the recovered past track P"}
  prior_uniform:
    plugin: std.text
    params: {text: "target never seen in the history: no track, uniform prior"}
subprograms:
  recover:
    in: {video: Video, target: string, step: int}
    out: {track: Track3D, recovered: bool, from_frame: int}
    do:
      - call: tracks.none               # the answer when no past frame shows it
        out: {track: track, valid: recovered}
      - set: {from_frame: -1}
      - for: k                          # sampled past frames, most recent first
        in: range(len(video) - 2, -1, -step)
        budget: 1000
        until: recovered
        do:
          - call: frames.at
            in: {video: video, index: k}
            out: {frame: past}
          - call: reasoner.point
            in: {target: target, frame: past}
            out: {pixel: candidate, visible: seen}
          - if: seen
            then:
              - call: tracks.query
                in: {pixel: candidate}
              - call: tracker.track     # through the whole history, both ways from k
                in: {video: video, query_frame: k, queries: queries}
              - call: tracks.at_end     # a track still seen at the end is not the hidden target
              - if: not visible_at_end
                then:
                  - call: tracks.last_seen
                    in: {video: video}
                    out: {frame: seen_frame, pixel: seen_pixel, index: seen_index}
                  - call: reasoner.verify
                    in: {target: target, frame: seen_frame, pixel: seen_pixel}
                  - if: match
                    then:
                      - call: tracks.lift
                        in: {video: video}
                        out: {track: track, valid: recovered}
                      - set: {from_frame: k}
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
      - set: {step: 3}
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
  record: [target, visible, recovered, from_frame, prior, track, track_error, target_seen]
