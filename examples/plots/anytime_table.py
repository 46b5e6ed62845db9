#!/usr/bin/env python3
"""One markdown table row per AO-B-EST aobest-bench JSON file (written with
--json): how far the cost fell after the first plan. Per file: queries
solved, the median cost of the first plan and of the last, the mean and
median relative fall (1 - last / first, over the solved queries), the
improvements per solved query, and the mean Monte-Carlo success, strict and
as executed. A file whose scene appeared in an earlier file is also compared
with that one on the queries both solved (same seeds): the median ratio of
their last costs.

    examples/plots/anytime_table.py base/peg-5d.json lever/peg-5d.json ...
"""
import json
import statistics
import sys


def cell(value, form):
    return "-" if value is None else form % value


def load(path):
    with open(path) as f:
        return json.load(f)


def solved_costs(data):
    """{seed: (first cost, last cost, improvements)} over the solved queries."""
    out = {}
    for q in data["queries"]:
        history = q.get("cost_history") or []
        if q["solved"] and history:
            out[q["seed"]] = (history[0][1], history[-1][1], len(history) - 1)
    return out


def row(path, data, baseline):
    costs = solved_costs(data)
    falls = [1 - last / first for first, last, _ in costs.values()]
    summary = data["summary"]
    strict = summary.get("mean_eval_success")
    executed = summary.get("mean_eval_success_as_executed")
    paired = None
    if baseline is not None:
        base = solved_costs(baseline)
        ratios = [costs[s][1] / base[s][1] for s in costs if s in base]
        if ratios:
            paired = "%.3f (%d queries)" % (statistics.median(ratios), len(ratios))
    return "| %s | %s | %d/%d | %s | %s | %s | %s | %s | %s | %s | %s |" % (
        data["scene"], path, len(costs), len(data["queries"]),
        cell(statistics.median(c[0] for c in costs.values()) if costs else None, "%.4f"),
        cell(statistics.median(c[1] for c in costs.values()) if costs else None, "%.4f"),
        cell(100 * statistics.mean(falls) if falls else None, "%.1f %%"),
        cell(100 * statistics.median(falls) if falls else None, "%.1f %%"),
        cell(statistics.mean(c[2] for c in costs.values()) if costs else None, "%.1f"),
        cell(None if strict is None else 100 * strict, "%.1f %%"),
        cell(None if executed is None else 100 * executed, "%.1f %%"),
        "-" if paired is None else paired)


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    print("| scene | file | solved | median first cost | median last cost | mean fall | median fall | "
          "improvements per query | mean MC success, strict | as executed | last cost / first file's, paired |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    first_of_scene = {}
    for path in sys.argv[1:]:
        data = load(path)
        print(row(path, data, first_of_scene.get(data["scene"])))
        first_of_scene.setdefault(data["scene"], data)


if __name__ == "__main__":
    main()
