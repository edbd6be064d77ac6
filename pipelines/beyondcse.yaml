# The paper's method: event-referential grasping with event-conditioned active
# perception (video reasoning, then, when the target is hidden, a TSDF map, an
# event-prior belief over the admissible workspace Omega, feasible belief-guided
# views scored by Eq. 5, executed, integrated, Point on every new view, Eq. 6
# updates; a target Point sees where the depth has a hole does not end the
# search: the next view may lift it), the same grasp stack as the main job: grasp validation by
# grasp_generator.antipodal in the sub-program grasp_target (a feasible plan, a
# target-centred refinement view that counts against view_budget, or abstention
# with its reason). ablations/topdown_grasps.yaml keeps grasp.topdown.
#
# The event track P is recovered from the history by video reasoning (the
# sub-program `recover`: Point on past frames, recent to early, tracker.lk
# through the history, the appearance check, the lift of the visible samples);
# in simulation only the oracle reasoner and the metrics read ground truth (the
# run record marks them).
#
# The view budget is the pipeline param view_budget (--set view_budget=N, at
# most the loop's budget of 16). Views are counted after the initial
# observation: every executed camera move is one. The driver plans every move
# against the map (unknown space blocks the gripper inside the workspace).
bcse: 1
name: beyondcse
description: Event-conditioned active perception (belief, feasible views, transmittance-aware scoring, Bayesian update) after video reasoning.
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
  mapping:
    plugin: mapping.tsdf
  tracker:                              # past-track recovery (sub-program recover)
    plugin: tracker.lk
  frames:
    plugin: video.frame_at
  tracks:
    plugin: video.tracks                # a target nearer than the D435's 0.17 m has no depth of its own
    params: {max_radius: 30}            # at the pixel: the lift looks further for its valid part
  belief:
    plugin: belief.event_prior
  focus:                                # the grasp stage's focus on the unknown space around p*
    plugin: belief.event_prior          # (grasp_target; the ablations keep it: one grasp stack)
  views:
    plugin: view_generator.belief_guided
  scorer:
    plugin: view_scorer.belief_visibility
  picture:
    plugin: viz.belief_topdown
  true_box:
    plugin: metric.target_box          # evaluation only: the true box drawn into eval_*.png
  belief_mass:
    plugin: metric.belief_mass         # evaluation only: b_t's mass in the true box, step by step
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
  no_grasp:
    plugin: std.text
    params: {text: "grasp validation ended without a plan"}
  not_refined:
    plugin: std.text
    params: {text: "abstain: the arm could not take the refinement view"}
# Past-track recovery (the paper's Video Reasoning for a hidden target): sampled
# past frames, most recent first; a candidate Point finds is tracked through the
# whole history at its full frame rate; a track still seen at the end is not the
# hidden target; the rest get the appearance check at their last sighting (if
# that fails but the candidate itself passes, the track is kept up to the
# candidate's frame); the first that passes is lifted (visible samples with
# valid depth, base frame) to P = (q_1..q_m), which seeds belief.init.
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
                    else:                   # its later sightings are not the target (the point slid off):
                      - call: reasoner.verify   # if the candidate itself passes, keep the track up to k
                        in: {target: target, frame: past, pixel: candidate}
                        out: {match: candidate_match}
                      - if: candidate_match
                        then:
                          - call: tracks.cut
                            in: {index: k}
                          - call: tracks.lift
                            in: {tracks: cut, video: video}
                            out: {track: track, valid: recovered}
                          - set: {from_frame: k}
  grasp_target:                         # grasp validation: a feasible plan, a refinement view (counts as a view) or abstention;
                                        # ablations/topdown_grasps.yaml replaces it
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
                    then:                     # the search's own feasible views, on a belief focused at p*
                      - call: tracks.at_point # (the unknown space around the target, which hides the
                        in: {point: point}    # space the fingers need)
                        out: {track: focus_track}
                      - call: focus.init
                        in: {track: focus_track}
                        out: {belief: focus_belief}
                      - call: views.generate
                        in: {belief: focus_belief}
                        out: {views: candidates}
                      - if: none
                        then:
                          - set: {grasp_done: true}  # abstain: reason says why
                        else:
                          - call: scorer.score
                            in: {views: candidates, belief: focus_belief, frame: frame}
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
      - call: frames.stride             # step: search as many past frames as the MLLM sees
        in: {video: video}
      - run: recover                    # the event track P (empty: never seen, uniform b_0)
        in: {video: video, target: target, step: step}
        out: {track: track, recovered: recovered, from_frame: from_frame}
      - call: belief.init               # belief b_0
        in: {track: track}
      - call: belief_mass.track         # evaluation: mass of b_0 in the true box
        out: {mass: target_mass, rising: mass_rising}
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
                      - call: lift.lift         # point (p*), valid
                        in: {frame: frame}
                      - if: valid
                        then:
                          - set: {stop: true}
                          - call: localization.check
                            out: {inside: localized}
                          - run: grasp_target
                            in: {point: point, frame: frame, views: views, view_budget: view_budget}
                        else:                   # seen, but its pixel has no depth (a hole, the stereo
                          - call: no_point.get  # shadow): the search goes on for a view that lifts it
                            out: {value: reason}
                          - set: {missed: false}
                          - call: belief.update
                            in: {frame: frame, missed: missed}
                          - call: belief_mass.track
                            out: {mass: target_mass, rising: mass_rising}
                    else:
                      - set: {missed: true}
                      - call: belief.update     # Eq. 6 in place
                        in: {frame: frame, missed: missed}
                      - call: belief_mass.track # evaluation: did the update move mass to the truth?
                        out: {mass: target_mass, rising: mass_rising}
result:
  success: success
  cause: reason
  record: [target, cue, visible, views, localized, collision, success, reason, target_mass, mass_rising]
