# Ablation: the grasp stack before grasp validation: grasp.topdown proposes one
# vertical grasp at the pointed pixel, executed without a feasibility check,
# refinement view or abstention (the method's default is grasp_generator.antipodal).
bcse: 1
extends: ../beyondcse.yaml
name: topdown_grasps
description: The method with grasp.topdown (one vertical grasp at p*, no grasp validation) instead of grasp_generator.antipodal.
stages:
  grasps:
    plugin: grasp.topdown
subprograms:
  grasp_target:                         # one vertical grasp at p*
    in: {map: Map, point: Point3, frame: RgbdFrame, views: int, view_budget: int}
    out: {views: int, success: bool, reason: string, collision: bool}
    do:
      - call: grasps.propose            # grasps
        in: {point: point}
      # Planned without the map: under the shared collision policy the unknown
      # space above a target seen from one view blocks the top-down gripper
      # (with the map, the pre-grasp of every default-scene query is refused).
      # Execution still stops on contact.
      - call: robot.grasp               # lifted, reason, collision
        in: {grasps: grasps}
      - call: grasp_metric.check        # success, grasped; cause: what was lifted instead of the target
        in: {reason: reason}
        out: {cause: reason}
