# The method (beyondcse.yaml) with the paper's grasp validation:
# grasp_generator.antipodal in the sub-program grasp_target instead of
# grasp.topdown: a feasible plan, a target-centred refinement view (it counts
# against view_budget) or abstention with its reason. Not yet the default: on
# scenes/default.yaml it abstains on all four queries today (no collision-free
# antipodal pose after two refinement views; plugins/grasp/antipodal/README.md).
bcse: 1
extends: beyondcse.yaml
name: beyondcse_antipodal
description: The method (beyondcse.yaml) with grasp validation by grasp_generator.antipodal (plan, refinement view or abstention).
stages:
  grasps:
    plugin: grasp_generator.antipodal
  no_grasp:
    plugin: std.text
    params: {text: "grasp validation ended without a plan"}
  not_refined:
    plugin: std.text
    params: {text: "abstain: the arm could not take the refinement view"}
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
              - call: grasp_metric.check    # success, grasped; cause: what was lifted instead of the target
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
                  - set: {grasp_done: true}  # abstain: reason says why
