# Baseline: Breyer et al. 2022 (closed-loop next-best-view for target-driven
# grasping). Given the target's ground-truth 3D box (through the ground-truth
# door), 16 views on a half sphere around it (view_generator.target_sphere),
# ranked by the rear-side information gain through the TSDF
# (view_scorer.breyer_ig); the search stops when the best view gains under
# min_gain = 10 voxels. No belief, no event history. The same reasoner and
# grasp stack as the method (grasp_generator.antipodal, associating the target
# surface inside the true box), the same view budget (the view_budget param).
# Breyer et al.'s code applies the 10-voxel stop only once its window of T = 10
# views is filled, of an 80-view limit, both counted in 4 Hz frames along a
# continuous path. Here views are discrete and share the budget of 8: the same
# eighth of the budget is gain_window = 1, so the first view is always taken
# (on a hidden target the box holds no observed surface yet, every gain is 0,
# and a stop from the start would never look) and the stop applies from then on.
bcse: 1
name: breyer
description: Breyer et al. 2022 next-best-view search given the true target box (target_sphere + breyer_ig), same grasp stack.
params:
  view_budget: 8
  min_gain: 10                          # Breyer et al.'s stop: the best view gains fewer voxels
  gain_window: 1                        # views taken before the stop applies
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
    plugin: grasp_generator.antipodal
  mapping:
    plugin: mapping.tsdf
  views:
    plugin: view_generator.target_sphere
  scorer:
    plugin: view_scorer.breyer_ig
  true_box:
    plugin: truth.target_box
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
    params: {text: "no view gains min_gain voxels or more (the stop rule)"}
  not_moved:
    plugin: std.text
    params: {text: "the arm could not take the best view"}
  no_grasp:
    plugin: std.text
    params: {text: "grasp validation ended without a plan"}
  not_refined:
    plugin: std.text
    params: {text: "abstain: the arm could not take the refinement view"}
subprograms:
  grasp_target:                         # the method's grasp validation, associated inside the given box
    in: {map: Map, point: Point3, frame: RgbdFrame, box: OrientedBox3, views: int, view_budget: int, min_gain: int}
    out: {views: int, success: bool, reason: string, collision: bool}
    do:
      - set: {success: false, collision: false, grasp_done: false}
      - call: no_grasp.get
        out: {value: reason}
      - loop: grasp_validation
        budget: 4
        until: grasp_done or collision
        do:
          - set: {may_refine: views < view_budget}
          - call: grasps.generate         # grasps, plan, feasible, refine, view, complete, reason
            in: {target: point, box: box, frame: frame, may_refine: may_refine}
          - if: feasible
            then:
              - set: {grasp_done: true}
              - call: robot.grasp         # lifted, reason, collision
                in: {grasps: plan, map: map}
              - call: grasp_metric.check  # success, grasped; cause: what was lifted instead of the target
                in: {reason: reason}
                out: {cause: reason}
            else:
              - if: refine
                then:
                  - call: robot.move_camera   # the target-centred refinement view
                    in: {view: view, map: map}
                    out: {moved: refined, reason: move_reason}
                  - if: refined
                    then:
                      - set: {views: views + 1}
                      - call: robot.observe   # frame
                      - call: mapping.integrate
                        in: {frame: frame}
                    else:
                      - set: {grasp_done: true}
                      - call: not_refined.get
                        out: {value: reason}
                else:
                  - if: may_refine            # the arm reaches none of the generator's target-centred views:
                    then:                     # the baseline's own next best view of the box, its stop rule kept
                      - call: views.generate
                        in: {box: box}
                        out: {views: candidates}
                      - if: none
                        then:
                          - set: {grasp_done: true}  # abstain: reason says why
                        else:
                          - call: scorer.score
                            in: {views: candidates, frame: frame, box: box}
                          - if: none or best_score < min_gain
                            then:
                              - set: {grasp_done: true}
                            else:
                              - call: robot.move_camera
                                in: {view: best, map: map}
                                out: {moved: refined, reason: move_reason}
                              - if: refined
                                then:
                                  - set: {views: views + 1}
                                  - call: robot.observe
                                  - call: mapping.integrate
                                    in: {frame: frame}
                                else:
                                  - set: {grasp_done: true}
                                  - call: not_refined.get
                                    out: {value: reason}
                    else:
                      - set: {grasp_done: true}  # abstain: reason says why

program:
  - set: {views: 0, collision: false, localized: false}
  - call: robot.history                 # video, initial
  - call: reasoner.record               # events
  - call: reasoner.select               # target, cue
  - call: reasoner.locate               # initial_box, found
    in: {frame: initial}
    out: {box: initial_box}
  - call: reasoner.point                # Point in the crop first ...
    in: {frame: initial, box: initial_box}
  - if: not visible and found
    then:
      - call: expand.expand             # ... then in an expanded crop ...
        in: {box: initial_box, frame: initial}
      - call: reasoner.point
        in: {frame: initial, box: expanded}
  - if: not visible                     # ... then in the full image
    then:
      - call: reasoner.point
        in: {frame: initial}
  - call: mapping.create                # map M_0 from the initial view
    in: {frame: initial}
  - call: true_box.get                  # the baseline is given the true box (ground-truth door)
    out: {box: true_box}
  - if: visible
    then:
      - call: lift.lift                 # point (p*), valid
        in: {frame: initial}
      - call: localization.check        # localized (p* in the box), distance
        out: {inside: localized}
      - if: valid
        then:
          - run: grasp_target           # views, success, reason, collision
            in: {point: point, frame: initial, box: true_box, views: views, view_budget: view_budget, min_gain: min_gain}
        else:
          - set: {success: false}
          - call: no_point.get
            out: {value: reason}
    else:
      - set: {success: false, stop: false}
      - call: not_found.get
        out: {value: reason}
      - loop: view_search
        budget: 16
        until: stop or collision or views >= view_budget
        do:
          - call: views.generate        # candidates, none
            in: {box: true_box}
            out: {views: candidates}
          - if: none
            then:
              - set: {stop: true}
              - call: no_view.get
                out: {value: reason}
            else:
              - call: scorer.score      # ranked, best, best_score (its gain in voxels)
                in: {views: candidates, frame: initial, box: true_box}
              - if: none or (views >= gain_window and best_score < min_gain)
                then:
                  - set: {stop: true}
                  - call: low_gain.get
                    out: {value: reason}
                else:
                  - call: robot.move_camera # moved, reason, collision
                    in: {view: best, map: map}
                    out: {reason: move_reason}
                  - if: not moved
                    then:
                      - set: {stop: true}
                      - call: not_moved.get
                        out: {value: reason}
                    else:
                      - set: {views: views + 1}
                      - call: robot.observe         # frame
                      - call: mapping.integrate     # keyframe
                        in: {frame: frame}
                      - call: reasoner.point        # pixel, visible
                        in: {frame: frame}
                      - if: visible
                        then:
                          - call: lift.lift         # point (p*), valid
                            in: {frame: frame}
                          - if: valid
                            then:
                              - set: {stop: true}
                              - call: localization.check
                                out: {inside: localized}
                              - run: grasp_target
                                in: {point: point, frame: frame, box: true_box, views: views, view_budget: view_budget, min_gain: min_gain}
                            else:                   # seen, but no depth at its pixel: the search goes on,
                              - call: no_point.get  # as the method's does
                                out: {value: reason}
result:
  success: success
  cause: reason
  record: [target, cue, visible, views, localized, collision, success, reason]
