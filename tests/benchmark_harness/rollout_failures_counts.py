#!/usr/bin/env python3
"""Checks examples/plots/rollout_failures.py against an aobest-bench --json
file it reads: it counts every rollout of the solved queries once, its
strict and as-executed outcomes are the file's, and with --noise each
rollout falls in exactly one band of each offset measure.
Exits non-zero, naming the first disagreement."""
import contextlib
import io
import json
import os
import re
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "examples", "plots"))
import rollout_failures  # noqa: E402


def fail(message):
    print("rollout_failures_counts: " + message)
    sys.exit(1)


def main(path):
    with open(path) as f:
        data = json.load(f)
    solved = [q for q in data["queries"] if q["solved"]]
    expected = sum(len(q["rollouts"]["assembled"]) for q in solved)
    strict = sum(1 for q in solved for a, s in zip(q["rollouts"]["assembled"], q["rollouts"]["over_limit_segment"])
                 if a and s is None)
    executed = sum(1 for q in solved for a in q["rollouts"]["assembled"] if a)
    totals, _, _, _, _, records = rollout_failures.analyse([path], 0.001)
    if totals["rollouts"] != expected or len(records) != expected:
        fail("%d rollouts counted, %d records, the file has %d" % (totals["rollouts"], len(records), expected))
    if totals["strict_success"] != strict:
        fail("%d strict successes counted, the file has %d" % (totals["strict_success"], strict))
    if sum(1 for _, ok, _ in records if ok) != executed:
        fail("the records' as-executed successes differ from the file's %d" % executed)
    report = io.StringIO()
    with contextlib.redirect_stdout(report):
        rollout_failures.print_offset_bands(records, 0.001, 0.01)
    counts = [int(n) for n in re.findall(r"of +(\d+) ", report.getvalue())]
    measures = report.getvalue().count(":\n") - 1
    if measures != 2 or sum(counts) != 2 * expected:
        fail("the bands of %d measures hold %d rollouts, not 2 x %d:\n%s" % (measures, sum(counts), expected,
                                                                             report.getvalue()))
    print("rollout_failures_counts: %d rollouts, each once" % expected)


if __name__ == "__main__":
    main(sys.argv[1])
