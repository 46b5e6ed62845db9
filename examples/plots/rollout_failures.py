#!/usr/bin/env python3
"""Which fresh grasps a plan fails, and how: reads aobest-bench JSON files
(written with --json, rollouts > 0), or one line of an aobest-campaign JSON
file (--line SCENE/PLANNER[/N], --evaluation NAME), and prints, over the solved
queries,

  - how the rollouts ended: assembled within the limit, removed by the
    strict reading (and in which segment of the plan, as a share of its
    length), assembled only as executed, stopped where the plan's set point
    left the bounds, ended outside the goal ball or not at rest;
  - whether the failing grasps lie beyond the planning cloud: for each free
    axis of the grasp error, the share of rollouts whose grasp is outside
    the range the planner's N grasps spanned on that axis, for failures and
    for successes.

  - with --noise, the as-executed failure rate by how far the grasp is off:
    its lateral offset (x, y) and its tilt (rotation about x and y), in units
    of the noise's sigmas (z is the insertion axis of the shipped scenes),
    with the failures' median final distance from the goal.

    examples/plots/rollout_failures.py peg-3d.json [more.json ...]
    examples/plots/rollout_failures.py --line peg-5d/ao-best --evaluation simbody-100 table1.json.gz
"""
import argparse
import json

from results_file import open_results

AXES = ["x", "y", "z", "rx", "ry", "rz"]


def grasp_vectors(grasps):
    return [p + r for p, r in zip(grasps["position_m"], grasps["rotation_rad"])]


def free_axes(vectors):
    """Axes on which the grasps vary at all."""
    return [a for a in range(6) if any(abs(v[a]) > 0.0 for v in vectors)]


def beyond(vector, low, high, axes):
    """The free axes on which `vector` lies outside [low, high]."""
    return [a for a in axes if vector[a] < low[a] or vector[a] > high[a]]


def evaluated_queries(data, line, evaluation):
    """(query, its rollouts) of a bench file, or of one line and evaluation of a campaign file."""
    if "groups" not in data:
        return [(q, q.get("rollouts")) for q in data["queries"]]
    scene, planner, particles = (line.split("/") + [None])[:3]
    groups = [g for g in data["groups"] if g["scene"] == scene and g["planner"] == planner
              and (particles is None or g["particles"] == int(particles))]
    if not groups:
        raise SystemExit("--line: no line '%s' in this campaign" % line)
    group = groups[0]
    if evaluation not in group["evaluations"]:
        raise SystemExit("--evaluation: '%s' is not one of %s" % (evaluation, ", ".join(group["evaluations"])))
    e = group["evaluations"].index(evaluation)
    return [(q, q["rollouts"][e]) for q in group["queries"] if q.get("selected", True) and "rollouts" in q]


def analyse(paths, radius, line=None, evaluation=None):
    totals = {"rollouts": 0, "strict_success": 0, "removed": 0, "executed_only": 0, "out_of_bounds": 0,
              "outside": 0, "moving": 0}
    removal_position = []  # segment index / segments, per removed rollout
    outside_distance = []  # final distance from the goal, per rollout not assembled
    beyond_counts = {"failed": [0, 0], "succeeded": [0, 0]}  # [beyond on some axis, all]
    per_axis = {}
    records = []  # (grasp vector, assembled as executed, final distance from the goal), per rollout
    for path in paths:
        with open_results(path) as f:
            data = json.load(f)
        if "groups" in data and not (line and evaluation):
            raise SystemExit("%s is a campaign file: give --line and --evaluation" % path)
        for q, rolled in evaluated_queries(data, line, evaluation):
            if not q["solved"] or not rolled or not rolled["assembled"]:
                continue
            planned = grasp_vectors(q["planning_grasps"])
            fresh = grasp_vectors(rolled["grasps"])
            axes = free_axes(planned + fresh)
            low = [min(v[a] for v in planned) for a in range(6)]
            high = [max(v[a] for v in planned) for a in range(6)]
            for i, vector in enumerate(fresh):
                totals["rollouts"] += 1
                removed_in = rolled["over_limit_segment"][i]
                assembled = rolled["assembled"][i]
                strict_ok = assembled and removed_in is None
                if strict_ok:
                    totals["strict_success"] += 1
                if removed_in is not None:
                    totals["removed"] += 1
                    removal_position.append(removed_in / max(1, q["segments"]))
                    if assembled:
                        totals["executed_only"] += 1
                # Files written before rollouts could leave the bounds lack the column.
                left_bounds = rolled.get("out_of_bounds_segment", [None] * len(fresh))[i] is not None
                if left_bounds:
                    totals["out_of_bounds"] += 1
                elif not assembled:
                    outside_distance.append(rolled["goal_distance_m"][i])
                    if rolled["goal_distance_m"][i] >= radius:
                        totals["outside"] += 1
                    else:
                        totals["moving"] += 1
                records.append((vector, assembled, rolled["goal_distance_m"][i]))
                outside = beyond(vector, low, high, axes)
                key = "succeeded" if strict_ok else "failed"
                beyond_counts[key][0] += 1 if outside else 0
                beyond_counts[key][1] += 1
                for a in outside:
                    per_axis.setdefault(AXES[a], [0, 0])[0 if key == "failed" else 1] += 1
    return totals, removal_position, outside_distance, beyond_counts, per_axis, records


BANDS = [(0.0, 0.5), (0.5, 1.0), (1.0, 1.5), (1.5, 2.0), (2.0, 2.5), (2.5, float("inf"))]


def print_offset_bands(records, translation_sigma, rotation_sigma):
    measures = [("lateral offset |(x, y)|", lambda v: (v[0] ** 2 + v[1] ** 2) ** 0.5 / translation_sigma),
                ("tilt |(rx, ry)|", lambda v: (v[3] ** 2 + v[4] ** 2) ** 0.5 / rotation_sigma)]
    print("failure as executed by the grasp's offset, in sigmas (failures' median final distance from the goal):")
    for name, measure in measures:
        print("  %s:" % name)
        for low, high in BANDS:
            band = [(ok, d) for v, ok, d in records if low <= measure(v) < high]
            failed = sorted(d for ok, d in band if not ok)
            if band:
                median = "%.1f mm" % (1e3 * failed[len(failed) // 2]) if failed else "-"
                print("    [%.1f, %s): %6s of %4d  (%s)" % (low, "%.1f" % high if high < float("inf") else "inf",
                                                         share(len(failed), len(band)), len(band), median))


def quartiles(values):
    values = sorted(values)
    return tuple(values[int(q * (len(values) - 1))] for q in (0.25, 0.5, 0.75))


def share(k, n):
    return "-" if n == 0 else "%.1f %%" % (100.0 * k / n)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("json", nargs="+", help="aobest-bench --json files, or one aobest-campaign file")
    parser.add_argument("--line", help="campaign files: the line, as SCENE/PLANNER[/N] (e.g. peg-5d/ao-best, "
                                       "peg-3d/best/12; without N the first such line)")
    parser.add_argument("--evaluation", help="campaign files: the rollouts, e.g. simbody-100")
    parser.add_argument("--radius", type=float, default=0.001,
                        help="the goal ball's radius in m, to tell 'outside' from 'not at rest' (default 0.001)")
    parser.add_argument("--noise", type=float, nargs=2, metavar=("TRANSLATION_SIGMA_M", "ROTATION_SIGMA_RAD"),
                        help="the scene's grasp noise: also print the failure by offset and tilt in its units")
    args = parser.parse_args()
    totals, removal_position, outside_distance, beyond_counts, per_axis, records = analyse(
        args.json, args.radius, args.line, args.evaluation)
    n = totals["rollouts"]
    if n == 0:
        print("no evaluated rollouts in these files (run aobest-bench with --rollouts and --json)")
        return
    print("%d rollouts of the solved queries" % n)
    print("  succeeded, strict:                  %s" % share(totals["strict_success"], n))
    print("  removed by the strict reading:      %s" % share(totals["removed"], n))
    print("    of which assembled as executed:   %s" % share(totals["executed_only"], n))
    print("  stopped where it left the bounds:   %s" % share(totals["out_of_bounds"], n))
    print("  not assembled, outside the ball:    %s" % share(totals["outside"], n))
    print("  not assembled, in it but moving:    %s" % share(totals["moving"], n))
    if removal_position:
        print("  removed at segment / segments: quartiles %.2f, %.2f, %.2f" % quartiles(removal_position))
    if outside_distance:
        print("  not assembled, final distance from the goal: quartiles %.1f, %.1f, %.1f mm"
              % tuple(1e3 * d for d in quartiles(outside_distance)))
    failed, succeeded = beyond_counts["failed"], beyond_counts["succeeded"]
    print("grasp beyond the planned grasps' range on some free axis:")
    print("  failed rollouts:     %s of %d" % (share(failed[0], failed[1]), failed[1]))
    print("  succeeded rollouts:  %s of %d" % (share(succeeded[0], succeeded[1]), succeeded[1]))
    for axis in AXES:
        if axis in per_axis:
            f, s = per_axis[axis]
            print("    axis %-2s: %s of failed, %s of succeeded" % (axis, share(f, failed[1]), share(s, succeeded[1])))
    if failed[1] and succeeded[1] and failed[0] and succeeded[0]:
        ratio = (failed[0] / failed[1]) / (succeeded[0] / succeeded[1])
        print("  a grasp beyond the cloud is %.1f times as common among failures" % ratio)
    if args.noise:
        print_offset_bands(records, *args.noise)


if __name__ == "__main__":
    main()
