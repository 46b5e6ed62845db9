#!/usr/bin/env python3
"""One markdown table row per aobest-bench JSON file (written with --json):
scene, queries solved, median time to the first plan, median expansions to
it and the median rate of expansions per second up to it (over the solved
queries), and the mean Monte-Carlo success of the plans, strict and, where
the file has it, as executed. A file may be gzipped (FILE.json.gz, as the kept ones are).

    examples/plots/bench_table.py docs/results/planner-power/mean-pose-cells/peg-3d.json docs/results/planner-power/spread-cells/peg-3d.json ...
"""
import gzip
import json
import statistics
import sys


def cell(value, form):
    return "-" if value is None else form % value


def load(path):
    with (gzip.open(path, "rt") if path.endswith(".gz") else open(path)) as f:
        return json.load(f)


def row(path):
    data = load(path)
    solved = [q for q in data["queries"] if q["solved"]]
    first = [q["time_to_first_s"] for q in solved]

    def to_first(q):
        # Files from before `iterations_to_first`: B-EST stops at its first
        # plan, so its iterations are those to the first.
        if "iterations_to_first" in q:
            return q["iterations_to_first"]
        return q["iterations"] if data["planner"] == "best" else None

    expansions = [to_first(q) for q in solved if to_first(q) is not None]
    rates = [to_first(q) / q["time_to_first_s"] for q in solved
             if to_first(q) is not None and q["time_to_first_s"] > 0]
    summary = data["summary"]
    strict = summary.get("mean_eval_success")
    executed = summary.get("mean_eval_success_as_executed")
    return "| %s | %s | %d/%d | %s | %s | %s | %s | %s |" % (
        data["scene"], path, len(solved), len(data["queries"]),
        cell(statistics.median(first) if first else None, "%.2f s"),
        cell(statistics.median(expansions) if expansions else None, "%.0f"),
        cell(statistics.median(rates) if rates else None, "%.0f"),
        cell(None if strict is None else 100 * strict, "%.1f %%"),
        cell(None if executed is None else 100 * executed, "%.1f %%"))


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    print("| scene | file | solved | median time to first | median expansions to first | expansions/s | "
          "mean MC success, strict | as executed |")
    print("|---|---|---|---|---|---|---|---|")
    for path in sys.argv[1:]:
        print(row(path))


if __name__ == "__main__":
    main()
