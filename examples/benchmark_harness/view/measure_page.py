#!/usr/bin/env python3
"""The size of a plan's page and its load time in headless chromium.

Writes the page of PLAN with aobest-view (50 fresh grasps unless told), then
opens it RUNS times with chromium --dump-dom and reports, per run, the wall
time of the whole chromium process and the page's own time from navigation
to its first drawn frame (#status data-load-ms, performance.now()); the same
for an empty page, chromium's start-up alone. Medians at the end.

    measure_page.py BUILD_DIR PLAN.json [--fresh 50] [--runs 7]
"""

import argparse
import os
import re
import statistics
import subprocess
import sys
import tempfile
import time

FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--use-angle=swiftshader", "--enable-unsafe-swiftshader",
         "--window-size=900,560", "--dump-dom"]


def load(url):
    started = time.monotonic()
    run = subprocess.run(["chromium", *FLAGS, url], capture_output=True, text=True, timeout=120)
    wall = time.monotonic() - started
    match = re.search(r'<div id="status"([^>]*)>', run.stdout)
    attributes = dict(re.findall(r'data-([a-z-]+)="([^"]*)"', match.group(1))) if match else {}
    return wall, attributes


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("build")
    parser.add_argument("plan")
    parser.add_argument("--fresh", type=int, default=50)
    parser.add_argument("--runs", type=int, default=7)
    args = parser.parse_args()
    work = tempfile.mkdtemp()
    page = os.path.join(work, "page.html")
    made = subprocess.run([os.path.join(args.build, "examples", "aobest-view"), "--plan", args.plan, "--fresh",
                           str(args.fresh), "--html", page], capture_output=True, text=True, check=True)
    print(made.stdout.strip())
    print("page: %d bytes (%.2f MB) for %s" % (os.path.getsize(page), os.path.getsize(page) / 1e6, args.plan))
    empty = os.path.join(work, "empty.html")
    with open(empty, "w") as f:
        f.write("<!DOCTYPE html><title>empty</title>")
    walls, page_ms, empty_walls = [], [], []
    for run in range(args.runs):
        wall, status = load("file://" + page + "#t=1")
        if status.get("status") != "ok":
            sys.exit("run %d: the page's status is %r" % (run + 1, status.get("status")))
        empty_wall, _ = load("file://" + empty)
        walls.append(wall)
        page_ms.append(float(status["load-ms"]))
        empty_walls.append(empty_wall)
        print("run %d: chromium --dump-dom %.2f s (an empty page: %.2f s); the page's navigation to first frame %.0f ms"
              % (run + 1, wall, empty_wall, page_ms[-1]))
    print("median of %d runs: chromium --dump-dom %.2f s, an empty page %.2f s; the page's navigation to first frame "
          "%.0f ms" % (args.runs, statistics.median(walls), statistics.median(empty_walls), statistics.median(page_ms)))


if __name__ == "__main__":
    main()
