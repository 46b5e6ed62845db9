#!/usr/bin/env python3
"""The Fig. 6 table from an aobest-campaign fig6 JSON file: per scene and N,
the plans, the failure rate (mean over plans of the share of failed
rollouts) under both readings with its standard error, the worst plan, and
the median time to plan, as markdown rows.

    examples/plots/particles_table.py docs/results/fig6.json.gz
"""
import json
import math
import statistics
import sys

from results_file import open_results


def failures(plans, key):
    return [1 - q[key][0] / q["trials"][0] for q in plans]


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    with open_results(sys.argv[1]) as f:
        data = json.load(f)
    scenes = []
    for g in data["groups"]:
        if g["scene"] not in scenes:
            scenes.append(g["scene"])
    for scene in scenes:
        groups = [g for g in data["groups"] if g["scene"] == scene]
        rows = {"plans": [], "strict": [], "strict_se": [], "executed": [], "executed_se": [], "worst": [],
                "time": []}
        for g in groups:
            plans = [q for q in g["queries"] if q["selected"]]
            strict = failures(plans, "successes")
            executed = failures(plans, "successes_as_executed")
            times = [q["time_to_first_s"] for q in g["queries"] if q["solved"]]
            rows["plans"].append("%d" % len(plans))
            rows["strict"].append("%.1f %%" % (100 * statistics.mean(strict)))
            rows["strict_se"].append("%.1f %%" % (100 * statistics.stdev(strict) / math.sqrt(len(strict))))
            rows["executed"].append("%.1f %%" % (100 * statistics.mean(executed)))
            rows["executed_se"].append("%.1f %%" % (100 * statistics.stdev(executed) / math.sqrt(len(executed))))
            rows["worst"].append("%.0f / %.0f %%" % (100 * max(strict), 100 * max(executed)))
            rows["time"].append("%.2f s" % statistics.median(times))
        print(scene)
        print("| N | " + " | ".join(str(g["particles"]) for g in groups) + " |")
        print("|---|" + "---|" * len(groups))
        for key, label in [("plans", "plans"), ("strict", "failure, strict"), ("strict_se", "standard error"),
                           ("executed", "failure, as executed"), ("executed_se", "standard error"),
                           ("worst", "worst plan, strict / as executed"), ("time", "median time to plan")]:
            print("| %s | %s |" % (label, " | ".join(rows[key])))


if __name__ == "__main__":
    main()
