# Baseline: Breyer et al. 2022 (closed-loop next-best-view for target-driven
# grasping). Given the target's ground-truth 3D box (through the ground-truth
# door), 16 views on a half sphere around it (view_generator.target_sphere),
# ranked by the rear-side information gain through the TSDF
# (view_scorer.breyer_ig, which drops views gaining under 10 voxels: the search
# stops when none is left). No belief, no event history. The same reasoner and
# grasp stack as the method, the same view budget (view_search.budget).
bcse: 1
name: breyer
description: Breyer et al. 2022 next-best-view search given the true target box (target_sphere + breyer_ig), same grasp stack.
stages:
  robot:
    plugin: robot_driver.sim
  reasoner:
    plugin: reasoner.oracle
    params: {miss_rate: 0.0, pixel_noise: 1.0}
  lift:
    plugin: std.lift
  localization:
    plugin: metric.localization
  grasp_metric:
    plugin: metric.grasp
  grasps:
    plugin: grasp.topdown
  mapping:
    plugin: mapping.tsdf
  views:
    plugin: view_generator.target_sphere
  scorer:
    plugin: view_scorer.breyer_ig
    params: {min_gain: 10}
  true_box:
    plugin: truth.target_box
  yes:
    plugin: std.flag
    params: {value: true}
  no:
    plugin: std.flag
    params: {value: false}
  no_point:
    plugin: std.text
    params: {text: "no valid depth at the pointed pixel"}
  no_view:
    plugin: std.text
    params: {text: "no feasible view remains"}
  not_found:
    plugin: std.text
    params: {text: "target not found within the view budget"}
  low_gain:
    plugin: std.text
    params: {text: "no view gains 10 voxels or more"}
program:
  - call: robot.history                 # video, initial
  - call: reasoner.record               # events
  - call: reasoner.select               # target, cue
  - call: reasoner.locate               # initial_box, found
    in: {frame: initial}
    out: {box: initial_box}
  - call: reasoner.point                # Point in the crop first ...
    in: {frame: initial, box: initial_box}
  - if: not visible                     # ... then in the full image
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
          - call: robot.grasp           # lifted, reason
          - call: grasp_metric.check    # success, grasped
        else:
          - call: no.get
            out: {value: success}
          - call: no_point.get
            out: {value: reason}
    else:
      - call: mapping.create            # map M_0
        in: {frame: initial}
      - call: true_box.get              # the baseline is given the true box
        out: {box: true_box}
      - loop: view_search
        budget: 8
        until: stop
        do:
          - call: views.generate        # views, none
            in: {box: true_box}
          - if: none
            then:
              - call: yes.get
                out: {value: stop}
              - call: no.get
                out: {value: success}
              - call: no_view.get
                out: {value: reason}
            else:
              - call: scorer.score      # ranked, best, none (no view gains 10 voxels)
                in: {views: views, frame: initial, box: true_box}
              - if: none
                then:
                  - call: yes.get
                    out: {value: stop}
                  - call: no.get
                    out: {value: success}
                  - call: low_gain.get
                    out: {value: reason}
                else:
                  - call: robot.move_camera # moved, reason
                    in: {view: best}
                  - if: not moved
                    then:
                      - call: yes.get
                        out: {value: stop}
                      - call: no.get
                        out: {value: success}
                    else:
                      - call: robot.observe         # frame
                      - call: mapping.integrate     # keyframe
                        in: {frame: frame}
                      - call: reasoner.point        # pixel, visible
                        in: {frame: frame}
                      - if: visible
                        then:
                          - call: yes.get
                            out: {value: stop}
                          - call: lift.lift         # point (p*), valid
                            in: {frame: frame}
                          - call: localization.check
                          - if: valid
                            then:
                              - call: grasps.propose
                              - call: robot.grasp
                              - call: grasp_metric.check
                            else:
                              - call: no.get
                                out: {value: success}
                              - call: no_point.get
                                out: {value: reason}
                        else:
                          - call: no.get
                            out: {value: stop}
                          - call: no.get
                            out: {value: success}
                          - call: not_found.get
                            out: {value: reason}
result:
  success: success
  cause: reason
  record: [target, cue, visible, success, reason]
