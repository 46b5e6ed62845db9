#!/usr/bin/env python3
"""Checks an aobest-bench --json file's two readings of its rollouts against
each other and against the per-rollout columns: every query with rollouts
has one entry per rollout in each column; its strict success is the share
of rollouts assembled and never removed, its as-executed success the share
assembled; a rollout that left the bounds is never assembled; a removal
falls within the plan's segments; and the summary means are those of the
queries.
Exits non-zero, naming the first disagreement."""
import json
import sys


def fail(message):
    print("eval_json_consistent: " + message)
    sys.exit(1)


def near(a, b):
    return abs(a - b) <= 1e-12


def main(path, rollouts):
    with open(path) as f:
        data = json.load(f)
    if data["eval_mode"] != "both":
        fail("eval_mode is %r, not 'both'" % data["eval_mode"])
    strict_rates, executed_rates = [], []
    for k, q in enumerate(data["queries"]):
        if not q["solved"]:
            continue
        r = q["rollouts"]
        for column in ("peak_force_N", "peak_torque_Nm", "over_limit_segment", "out_of_bounds_segment",
                       "goal_distance_m", "assembled"):
            if len(r[column]) != rollouts:
                fail("query %d: %d entries in %s, not %d" % (k, len(r[column]), column, rollouts))
        if len(r["grasps"]["position_m"]) != rollouts or len(q["planning_grasps"]["position_m"]) == 0:
            fail("query %d: grasps missing" % k)
        strict = sum(1 for a, s in zip(r["assembled"], r["over_limit_segment"]) if a and s is None) / rollouts
        executed = sum(1 for a in r["assembled"] if a) / rollouts
        if not near(strict, q["eval_success"]):
            fail("query %d: eval_success %r, the columns give %r" % (k, q["eval_success"], strict))
        if not near(executed, q["eval_success_as_executed"]):
            fail("query %d: eval_success_as_executed %r, the columns give %r"
                 % (k, q["eval_success_as_executed"], executed))
        if strict > executed:
            fail("query %d: more strict successes than as executed" % k)
        for i, s in enumerate(r["over_limit_segment"]):
            if s is not None and not (0 <= s < q["segments"]):
                fail("query %d rollout %d: removed in segment %r of %d" % (k, i, s, q["segments"]))
        for i, (a, s) in enumerate(zip(r["assembled"], r["out_of_bounds_segment"])):
            if s is not None and (a or not 0 <= s < q["segments"]):
                fail("query %d rollout %d: left the bounds in segment %r of %d, assembled %r"
                     % (k, i, s, q["segments"], a))
        strict_rates.append(strict)
        executed_rates.append(executed)
    if not strict_rates:
        fail("no solved query to check")
    summary = data["summary"]
    if not near(summary["mean_eval_success"], sum(strict_rates) / len(strict_rates)):
        fail("summary mean_eval_success disagrees with the queries")
    if not near(summary["mean_eval_success_as_executed"], sum(executed_rates) / len(executed_rates)):
        fail("summary mean_eval_success_as_executed disagrees with the queries")
    print("eval_json_consistent: %d plans, strict %.3f, as executed %.3f"
          % (len(strict_rates), summary["mean_eval_success"], summary["mean_eval_success_as_executed"]))


if __name__ == "__main__":
    main(sys.argv[1], int(sys.argv[2]))
