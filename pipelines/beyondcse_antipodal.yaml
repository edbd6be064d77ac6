# beyondcse.yaml with the paper's grasp validation: grasp_generator.antipodal in
# the sub-program grasp_target instead of grasp.topdown. Not yet the default:
# on scenes/default.yaml it lifts none of the three queries today (after two
# refinement views the driver refuses the candidates' paths through unknown
# map space; plugins/grasp/antipodal/README.md). A copy of beyondcse.yaml's
# search; keep it in step until it replaces the grasp lines there.
# The paper's method: event-referential grasping with event-conditioned active
# perception (video reasoning, then, when the target is hidden, a TSDF map, an
# event-prior belief over the admissible workspace Omega, feasible belief-guided
# views scored by Eq. 5, executed, integrated, Point on every new view, Eq. 6
# updates), the same grasp stack as the main job.
#
# The event track P comes from truth.event_track (the target's true visible
# positions over the history, through the ground-truth door) until video
# reasoning's track recovery lands. The oracle reasoner and the metrics read
# ground truth too; the run record marks all of them.
#
# The view budget is the pipeline param view_budget (--set view_budget=N, at
# most the loop's budget of 16). Views are counted after the initial
# observation: every executed camera move is one. The driver plans every move
# against the map (unknown space blocks the gripper inside the workspace).
# Grasp validation (sub-program grasp_target, grasp_generator.antipodal) may
# take target-centred refinement views: each counts against view_budget too.
bcse: 1
name: beyondcse_antipodal
description: The method (beyondcse.yaml) with grasp validation by grasp_generator.antipodal (plan, refinement view or abstention).
params:
  view_budget: 8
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
  no_grasp:
    plugin: std.text
    params: {text: "grasp validation ended without a plan"}
  not_refined:
    plugin: std.text
    params: {text: "abstain: the arm could not take the refinement view"}
  mapping:
    plugin: mapping.tsdf
  event_track:
    plugin: truth.event_track
  belief:
    plugin: belief.event_prior
  views:
    plugin: view_generator.belief_guided
  scorer:
    plugin: view_scorer.belief_visibility
  picture:
    plugin: viz.belief_topdown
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
  not_moved:
    plugin: std.text
    params: {text: "the arm could not take the best view"}

subprograms:
  grasp_target:                         # grasp validation: a feasible plan, a refinement view (counts as a view) or abstention
    in: {map: Map, point: Point3, frame: RgbdFrame, views: int, view_budget: int}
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
            in: {target: point, frame: frame, may_refine: may_refine}
          - if: feasible
            then:
              - set: {grasp_done: true}
              - call: robot.grasp         # lifted, reason, collision
                in: {grasps: plan, map: map}
              - call: grasp_metric.check  # success, grasped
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
  - if: visible
    then:
      - call: lift.lift                 # point (p*), valid
        in: {frame: initial}
      - call: localization.check        # localized (p* in the box), distance
        out: {inside: localized}
      - if: valid
        then:
          - run: grasp_target           # views, success, reason, collision
            in: {point: point, frame: initial, views: views, view_budget: view_budget}
        else:
          - set: {success: false}
          - call: no_point.get
            out: {value: reason}
    else:
      - call: event_track.track         # track P, valid
      - call: belief.init               # belief b_0
        in: {track: track}
      - call: true_box.get              # evaluation only: drawn into eval_*.png
        out: {box: true_box}
      - set: {success: false, stop: false}
      - call: not_found.get
        out: {value: reason}
      - loop: view_search
        budget: 16
        until: stop or collision or views >= view_budget
        do:
          - call: views.generate        # candidates, none
            in: {belief: belief}
            out: {views: candidates}
          - if: none
            then:
              - set: {stop: true}
              - call: no_view.get
                out: {value: reason}
            else:
              - call: scorer.score      # ranked, best
                in: {views: candidates, belief: belief, frame: initial}
              - call: picture.draw      # eval picture: b_t, scored views, chosen view, true box
                in: {views: ranked, best: best, box: true_box}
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
                      - set: {stop: true}
                      - call: lift.lift         # point (p*), valid
                        in: {frame: frame}
                      - call: localization.check
                        out: {inside: localized}
                      - if: valid
                        then:
                          - run: grasp_target
                            in: {point: point, frame: frame, views: views, view_budget: view_budget}
                        else:
                          - call: no_point.get
                            out: {value: reason}
                    else:
                      - set: {missed: true}
                      - call: belief.update     # Eq. 6 in place
                        in: {frame: frame, missed: missed}
result:
  success: success
  cause: reason
  record: [target, cue, visible, views, localized, collision, success, reason]
