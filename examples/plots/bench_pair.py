#!/usr/bin/env python3
"""Before against after: pairs of aobest-bench JSON files (--json, gzipped
or not), each pair the same scene, queries and seeds, one markdown row a pair: queries solved
in each, the median time to the first plan in each (over its solved
queries), and over the queries both solved, the mean cost of the plans
returned and the mean Monte-Carlo success of their plans, strict and as
executed, paired (the same queries on both sides).

    examples/plots/bench_pair.py BEFORE.json AFTER.json [BEFORE.json AFTER.json ...]
"""
import statistics
import sys

from bench_table import load


def median_first(data):
    first = [q["time_to_first_s"] for q in data["queries"] if q["solved"]]
    return "%.2f s" % statistics.median(first) if first else "-"


def paired_mean(pairs, key, scale=1.0, form="%.3f"):
    values = [(a[key], b[key]) for a, b in pairs if a.get(key) is not None and b.get(key) is not None]
    if not values:
        return "-", "-"
    return (form % (scale * statistics.mean(v for v, _ in values)),
            form % (scale * statistics.mean(v for _, v in values)))


def row(before_path, after_path):
    before, after = load(before_path), load(after_path)
    if [q["seed"] for q in before["queries"]] != [q["seed"] for q in after["queries"]]:
        sys.exit("%s and %s: the queries have different seeds, nothing to pair" % (before_path, after_path))
    pairs = [(a, b) for a, b in zip(before["queries"], after["queries"]) if a["solved"] and b["solved"]]
    solved = lambda data: "%d/%d" % (sum(q["solved"] for q in data["queries"]), len(data["queries"]))
    cost = paired_mean(pairs, "cost", form="%.4f")
    strict = paired_mean(pairs, "eval_success", 100.0, "%.1f %%")
    executed = paired_mean(pairs, "eval_success_as_executed", 100.0, "%.1f %%")
    return "| %s | %s → %s | %s → %s | %d | %s → %s | %s → %s | %s → %s |" % (
        before["scene"], solved(before), solved(after), median_first(before), median_first(after), len(pairs),
        cost[0], cost[1], strict[0], strict[1], executed[0], executed[1])


def main():
    paths = sys.argv[1:]
    if not paths or len(paths) % 2:
        sys.exit(__doc__)
    print("| scene | solved | median time to first | both solved | mean cost | MC success, strict | as executed |")
    print("|---|---|---|---|---|---|---|")
    for i in range(0, len(paths), 2):
        print(row(paths[i], paths[i + 1]))


if __name__ == "__main__":
    main()
