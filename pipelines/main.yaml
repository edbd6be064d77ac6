# The main job: event-referential grasping on the built-in scene.
#
# The wrist camera records the person's events from the observation pose; video
# reasoning (Record, Select, Locate, Point) finds the target in the last frame,
# the pixel is lifted with valid depth to the action point p*, scored against
# the target's annotated 3D box, and grasped. In simulation the reasoner is the
# oracle (ground truth through a miss-rate and pixel-noise model), so results
# are marked as having used ground truth. Hidden targets need event-conditioned
# active perception (its stages are not in the tree yet): here they fail with
# the reason recorded.
bcse: 1
name: main
description: Video reasoning, lifting and a top-down grasp on the built-in scene (oracle reasoner).
stages:
  robot:
    plugin: robot_driver.sim
  reasoner:
    plugin: reasoner.oracle
    params: {miss_rate: 0.0, pixel_noise: 1.0}
  expand:
    plugin: video.expand_box            # Point's expanded crop
    params: {factor: 2.0}
  lift:
    plugin: std.lift
  localization:
    plugin: metric.localization
  grasp_metric:
    plugin: metric.grasp
  grasps:
    plugin: grasp.topdown
  fail:
    plugin: std.flag
  no_point:
    plugin: std.text
    params: {text: "no valid depth at the pointed pixel"}
  not_visible:
    plugin: std.text
    params: {text: "target not visible in the initial view (event-conditioned active perception is not in the tree yet)"}
program:
  - call: robot.history                 # video, initial
  - call: reasoner.record               # events
  - call: reasoner.select               # target, cue
  - call: reasoner.locate               # box, found
    in: {frame: initial}
  - call: reasoner.point                # Point in the crop first ...
    in: {frame: initial, box: box}      # (the full image when Locate found no box)
  - if: not visible
    then:
      - if: found
        then:
          - call: expand.expand         # ... then in an expanded crop ...
            in: {box: box, frame: initial}
          - call: reasoner.point
            in: {frame: initial, box: expanded}
          - if: not visible             # ... then in the full image
            then:
              - call: reasoner.point
                in: {frame: initial}
  - if: visible
    then:
      - call: lift.lift                 # point (p*), valid
        in: {frame: initial}
      - call: localization.check        # inside, distance
      - if: valid
        then:
          - call: grasps.propose
          - call: robot.grasp           # lifted (something), reason
          - call: grasp_metric.check    # success (the target), grasped
        else:
          - call: fail.get
            out: {value: success}
          - call: no_point.get
            out: {value: reason}
    else:
      - call: fail.get
        out: {value: success}
      - call: not_visible.get
        out: {value: reason}
result:
  success: success
  cause: reason
  record: [target, cue, visible, point, valid, inside, distance, lifted, grasped, reason]
