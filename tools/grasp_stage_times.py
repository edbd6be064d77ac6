#!/usr/bin/env python3
"""Grasp-stage time per episode from RUN/timings.jsonl (issue 11's benchmark): the steps
of the sub-program grasp_target from the first grasps.generate to robot.grasp (inclusive),
and the time to the generate call that returned the plan (the first feasible grasp).
Usage: python3 tools/grasp_stage_times.py RUN_DIR..."""
import json, statistics, sys

def stage(steps):
    start = None
    for i, s in enumerate(steps):
        if "grasp_target" in s["step"] and s["op"] == "grasps.generate":
            start = i
            break
    if start is None:
        return None
    total, to_plan, end = 0.0, None, None
    for s in steps[start:]:
        if "grasp_target" not in s["step"]:
            continue
        total += s["ms"]
        if s["op"] == "grasps.generate":
            to_plan = total
        if s["op"] == "robot.grasp":
            end = total
            break
    return total, (to_plan if end is not None else None)

for path in sys.argv[1:]:
    rows = []
    for line in open(path.rstrip("/") + "/timings.jsonl"):
        j = json.loads(line)
        r = stage(j["steps"])
        name = f'{j["scene"].split("/")[-1]} {j["query"]}'
        if r is None:
            print(f"{name:40s} no grasp stage")
            continue
        rows.append(r)
        print(f"{name:40s} stage {r[0]/1000:6.3f} s" + (f"  to plan {r[1]/1000:6.3f} s" if r[1] else ""))
    st = [r[0] for r in rows]
    tp = [r[1] for r in rows if r[1]]
    print(f"{path}: {len(st)} stages, median {statistics.median(st)/1000:.3f} s"
          + (f"; to the plan ({len(tp)}) median {statistics.median(tp)/1000:.3f} s" if tp else ""))
