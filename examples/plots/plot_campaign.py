#!/usr/bin/python3
"""Draws the paper's figures from the JSON files aobest-campaign writes.

    plot_campaign.py [--out DIR] [--scenes DIR] RESULT.json ...

Each file is drawn by its "campaign": convergence gives fig4 (share of
queries solved over planning time) and fig5 (mean cost of the solved ones),
particles gives fig6 (failure rate against N), table1 the Table I analog,
trajectory fig2 (a Peg-3D plan with its particles). With --scenes, the
five benchmark scenes are drawn too (scenes.png). Every figure is written
as PNG and SVG. Needs Debian's python3-matplotlib.
"""

import argparse
import json
import math
import os
import sys

from results_file import open_results

import matplotlib

matplotlib.use("Agg")
# The same JSON gives the same SVG, so a redrawn figure shows in git only if it changed.
matplotlib.rcParams["svg.hashsalt"] = "aobest"
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.patches import Ellipse, Polygon  # noqa: E402

BENCHMARKS = ["peg-3d", "peg-5d", "puzzle-3d", "puzzle-5d", "rail-3d"]


def save(fig, out, name):
    for ext in ("png", "svg"):
        metadata = {"Date": None} if ext == "svg" else None
        fig.savefig(os.path.join(out, name + "." + ext), dpi=150, bbox_inches="tight", metadata=metadata)
    plt.close(fig)
    print("drew %s.png and %s.svg" % (name, name))


def time_grid(budget, points=400):
    return [budget * i / (points - 1) for i in range(points)]


def cost_at(query, t):
    best = math.inf
    for when, cost in query["cost_history"]:
        if when <= t:
            best = cost
    return best


def setting(data):
    return "%d queries of %g s, N = %d" % (len(data["groups"][0]["queries"]), data["time_budget_s"],
                                            data["groups"][0]["particles"])


def departures(data):
    """A second title line naming the campaign's departures from the paper, or ""."""
    levers = data.get("levers") or {}
    parts = list(levers.get("set", []))
    if levers.get("held_out"):
        parts.append("held-out check on %d grasps at %g%s%s" % (
            levers["held_out"], levers["held_out_min_success"], " (Wilson bound)" if levers.get("held_out_z") else "",
            " read as executed" if levers.get("held_out_reading") == "as-executed" else ""))
    if levers.get("shortcut_trials"):
        parts.append("%d shortcut attempts" % levers["shortcut_trials"])
    return "\ndepartures from the paper, every line but EST's: " + ", ".join(parts) if parts else ""


def draw_convergence(data, out):
    budget = data["time_budget_s"]
    grid = time_grid(budget)
    fig, ax = plt.subplots(figsize=(6, 3.6))
    for group in data["groups"]:
        queries = group["queries"]
        firsts = [q["time_to_first_s"] for q in queries if q["solved"]]
        solved = [sum(1 for f in firsts if f <= t) / len(queries) for t in grid]
        ax.step(grid, solved, where="post", label=group["scene"])
    ax.set_xlabel("planning time [s]")
    ax.set_ylabel("success rate")
    ax.set_ylim(-0.02, 1.02)
    ax.set_xlim(0, budget)
    ax.set_title("Fig. 4 analog: share of queries solved (%s)" % setting(data) + departures(data), fontsize=9)
    ax.legend(fontsize=8, loc="lower right")
    ax.grid(alpha=0.3)
    save(fig, out, "fig4")

    # (a) the paper's measure: the mean over the queries solved by t, which
    # also moves when a newly solved query joins; (b) each query against its
    # own first solution, which moves only when AO-x improves a plan.
    fig, (ax, rel) = plt.subplots(1, 2, figsize=(11, 3.6), layout="constrained")
    for group in data["groups"]:
        times, means, ratios = [], [], []
        for t in grid:
            solved = [q for q in group["queries"] if math.isfinite(cost_at(q, t))]
            if solved:
                times.append(t)
                means.append(sum(cost_at(q, t) for q in solved) / len(solved))
                ratios.append(sum(cost_at(q, t) / q["cost_history"][0][1] for q in solved) / len(solved))
        if times:
            ax.plot(times, means, label=group["scene"])
            rel.plot(times, ratios, label=group["scene"])
    ax.set_xlabel("planning time [s]")
    ax.set_ylabel("cost (spring work)")
    ax.set_xlim(0, budget)
    ax.set_title("Fig. 5 analog: mean cost of the solved queries, AO-B-EST (%s)" % setting(data) + departures(data),
                 fontsize=9)
    ax.legend(fontsize=8, loc="upper right")
    ax.grid(alpha=0.3)
    rel.set_xlabel("planning time [s]")
    rel.set_ylabel("cost / the query's first cost")
    rel.set_xlim(0, budget)
    rel.set_title("each solved query against its first solution (mean)", fontsize=9)
    rel.grid(alpha=0.3)
    save(fig, out, "fig5")


def failure_rates(group, successes="successes"):
    """Per solved plan: the share of its rollouts that failed, under the
    reading `successes` names (strict, or "successes_as_executed")."""
    rates = []
    for q in group["queries"]:
        if q["solved"] and q["trials"] and successes in q:
            rates.append(1.0 - q[successes][0] / q["trials"][0])
    return rates


def failure_curve(data, successes, label, scene):
    """N, mean failure rate and its standard error for each group of `scene` that has plans."""
    ns, means, errors = [], [], []
    for group in data["groups"]:
        if group["scene"] != scene:
            continue
        rates = failure_rates(group, successes)
        if not rates:
            continue
        mean = sum(rates) / len(rates)
        var = sum((r - mean) ** 2 for r in rates) / (len(rates) - 1) if len(rates) > 1 else 0.0
        ns.append(group["particles"])
        means.append(mean)
        errors.append(math.sqrt(var / len(rates)))
        print("  %s %s, N = %2d: failure rate %.3f over %d plans (standard error %.3f)"
              % (scene, label, group["particles"], mean, len(rates), errors[-1]))
    return ns, means, errors


def draw_particles(data, out):
    fig, ax = plt.subplots(figsize=(6, 3.6))
    scenes = []
    for group in data["groups"]:
        if group["scene"] not in scenes:
            scenes.append(group["scene"])
    ns, means = [], []
    for scene in scenes:
        curve = failure_curve(data, "successes", "strict", scene)
        if curve[0]:
            if not ns:
                ns, means = curve[0], curve[1]
            ax.errorbar(*curve[:2], yerr=curve[2], marker="o", capsize=3, label="%s, strict (the paper's reading)" % scene)
        executed = failure_curve(data, "successes_as_executed", "as executed", scene)
        if executed[0]:
            ax.errorbar(*executed[:2], yerr=executed[2], marker="s", capsize=3, linestyle="--",
                        label="%s, as executed" % scene)
    # The two values the paper's text gives (Sec. VI-C): EST 31 %, N = 12 1 %.
    ax.plot([1, 12], [0.31, 0.01], "x", color="red", ms=8, label="paper (text)")
    ax.set_xticks(ns)
    ax.legend(fontsize=8)
    if ns and ns[0] == 1:
        ax.annotate("standard EST", (ns[0], means[0]), textcoords="offset points", xytext=(8, 4), color="red",
                    fontsize=8)
    ax.set_xlabel("number of particles N")
    ax.set_ylabel("failure rate")
    ax.set_ylim(bottom=0)
    trials = data["groups"][0]["evaluations"][0]
    ax.set_title("Fig. 6 analog: Peg-3D, B-EST, %d plans per N, rollouts %s (mean ± standard error)"
                 % (len(data["groups"][0]["queries"]), trials) + departures(data), fontsize=9)
    ax.grid(alpha=0.3)
    save(fig, out, "fig6")


def percent(rate):
    return "-" if rate is None else "%.1f %%" % (100 * rate)


def number(value):
    return "-" if value is None else "%.3g" % value


def draw_table(data, out):
    rows = []
    for t in data["tests"]:
        rows.append([t["scene"], t["evaluation"], t.get("semantics", "strict"),
                     percent(t["est_success_rate"]), percent(t["ao_best_success_rate"]),
                     "%d of %d / %d of %d" % (t["est_plans"], t["est_queries"], t["ao_best_plans"], t["ao_best_queries"]),
                     "%d / %d" % (t["est_trials"], t["ao_best_trials"]), number(t["fisher_p"]),
                     number(t["welch_p"])])
    header = ["benchmark", "rollouts", "reading", "EST", "AO-B-EST", "plans", "trials", "Fisher p", "Welch p"]
    print("| " + " | ".join(header) + " |")
    print("|" + "---|" * len(header))
    for r in rows:
        print("| " + " | ".join(r) + " |")
    fig, ax = plt.subplots(figsize=(8, 0.4 + 0.3 * (len(rows) + 1)))
    ax.axis("off")
    if rows:
        # The plans column ("14 of 14 / 14 of 49") needs twice a number's width.
        table = ax.table(cellText=rows, colLabels=header, loc="center",
                         colWidths=[0.11, 0.13, 0.11, 0.08, 0.08, 0.19, 0.12, 0.09, 0.09])
        table.auto_set_font_size(False)
        table.set_fontsize(8)
    budget = ("%d expansions per query" % data["iterations"] if data.get("iterations")
              else "%g s per plan" % data["time_budget_s"])
    ax.set_title("Table I analog: success rates of EST and AO-B-EST (N = 10), " + budget + departures(data),
                 fontsize=9)
    save(fig, out, "table1")


def box_outline(box, frame=(0.0, 0.0, 0.0)):
    """The x-z section of a box (rotation about y only), in mm, placed by a planar frame (x, z, angle)."""
    hx, _, hz = box["half_extents"]
    cx, _, cz = box["position_m"]
    angle = box.get("rotation_rad", [0, 0, 0])[1]
    corners = []
    for sx, sz in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
        x, z = sx * hx, sz * hz
        # rotation about +y takes z towards x
        x, z = x * math.cos(angle) + z * math.sin(angle), -x * math.sin(angle) + z * math.cos(angle)
        x, z = x + cx, z + cz
        fx, fz, fa = frame
        x, z = x * math.cos(fa) + z * math.sin(fa) + fx, -x * math.sin(fa) + z * math.cos(fa) + fz
        corners.append((1000 * x, 1000 * z))
    return corners


def cuts_y0(box):
    """Whether a box (rotated at most about y) meets the section plane y = 0."""
    return abs(box["position_m"][1]) <= box["half_extents"][1]


def draw_scene(ax, scene, part_frames=(), title=None):
    for box in filter(cuts_y0, scene["environment"]["boxes"]):
        ax.add_patch(Polygon(box_outline(box), closed=True, facecolor="0.75", edgecolor="0.35", lw=0.6))
    for frame, style in part_frames:
        for box in scene["part"]["boxes"]:
            ax.add_patch(Polygon(box_outline(box, frame), closed=True, lw=0.8, **style))
    ax.set_aspect("equal")
    ax.set_xlabel("x [mm]")
    ax.set_ylabel("z [mm]")
    if title:
        ax.set_title(title, fontsize=9)


def frame_of(pose):
    x, _, z = pose["position_m"]
    angle = pose.get("rotation_rad", [0, 0, 0])[1]
    return (x, z, angle)


def draw_scenes(scene_dir, out):
    fig, axes = plt.subplots(2, 3, figsize=(13, 8.5), layout="constrained")
    panels = BENCHMARKS + ["rail-3d"]
    for i, (ax, name) in enumerate(zip(axes.flat, panels)):
        with open(os.path.join(scene_dir, name + ".json")) as f:
            scene = json.load(f)
        start = ({"facecolor": "none", "edgecolor": "tab:blue", "linestyle": "--"})
        goal = ({"facecolor": "tab:orange", "edgecolor": "tab:red", "alpha": 0.8})
        detail = i == len(BENCHMARKS)
        draw_scene(ax, scene, [(frame_of(scene["start"]), start), (frame_of(scene["goal"]), goal)],
                   "%s (x-z section at y = 0)%s" % (name, ", detail at the rail" if detail else ""))
        ax.autoscale_view()
        if detail:
            ax.set_xlim(-25, 25)
            ax.set_ylim(-3, 15)
    fig.suptitle("The five benchmarks as shipped: environment (grey), part at the start (dashed) and at the goal "
                 "(orange)", fontsize=10)
    save(fig, out, "scenes")


def covariance_ellipse(points, sigmas=2.0):
    n = len(points)
    mx = sum(p[0] for p in points) / n
    mz = sum(p[1] for p in points) / n
    sxx = sum((p[0] - mx) ** 2 for p in points) / max(1, n - 1)
    szz = sum((p[1] - mz) ** 2 for p in points) / max(1, n - 1)
    sxz = sum((p[0] - mx) * (p[1] - mz) for p in points) / max(1, n - 1)
    # eigen-decomposition of the 2×2 covariance
    tr, det = sxx + szz, sxx * szz - sxz * sxz
    gap = math.sqrt(max(0.0, tr * tr / 4 - det))
    l1, l2 = tr / 2 + gap, max(0.0, tr / 2 - gap)
    angle = math.degrees(math.atan2(l1 - sxx, sxz)) if abs(sxz) > 1e-18 else (0.0 if sxx >= szz else 90.0)
    return Ellipse((mx, mz), 2 * sigmas * math.sqrt(l1), 2 * sigmas * math.sqrt(l2), angle=angle, fill=False,
                   edgecolor="tab:purple", lw=0.8)


def draw_trajectory(data, out, scene_dir):
    fig, ax = plt.subplots(figsize=(6, 6))
    if scene_dir:
        with open(os.path.join(scene_dir, data["scene"] + ".json")) as f:
            draw_scene(ax, json.load(f))
    knots = data["knots"]
    sx = [1000 * k["set_point"][0] for k in knots]
    sz = [1000 * k["set_point"][1] for k in knots]
    ax.plot(sx, sz, "-", color="tab:green", lw=1.2, label="set point $x_d$")
    ax.plot(sx, sz, "s", color="tab:green", ms=3)
    for i, k in enumerate(knots):
        pts = [(1000 * p[0], 1000 * p[1]) for p in k["particles"] if p[2]]
        ax.scatter([p[0] for p in pts], [p[1] for p in pts], s=4, color="tab:blue",
                   label="particles (object origin)" if i == 0 else None)
        if len(pts) > 2:
            ellipse = covariance_ellipse(pts)
            if i == 0:
                ellipse.set_label("2σ covariance")
            ax.add_patch(ellipse)
    ax.set_aspect("equal")
    ax.set_xlim(min(sx) - 12, max(sx) + 12)
    ax.set_ylim(min(sz) - 35, max(sz) + 10)
    ax.set_xlabel("x [mm]")
    ax.set_ylabel("z [mm]")
    ax.set_title("Fig. 2 analog: %s plan (%s, N = %d), the belief at every knot" %
                 (data["scene"], data["planner"], data["particles"]), fontsize=9)
    ax.legend(fontsize=8, loc="upper left", bbox_to_anchor=(1.02, 1.0))
    save(fig, out, "fig2")


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("results", nargs="*", help="JSON files written by aobest-campaign")
    parser.add_argument("--out", default=".", help="directory for the figures")
    parser.add_argument("--scenes", help="examples/scenes: draw the benchmarks, and the scene behind fig2")
    args = parser.parse_args()
    os.makedirs(args.out, exist_ok=True)
    for path in args.results:
        with open_results(path) as f:
            data = json.load(f)
        kind = data.get("campaign")
        print("%s: campaign %s" % (path, kind))
        if kind == "convergence":
            draw_convergence(data, args.out)
        elif kind == "particles":
            draw_particles(data, args.out)
        elif kind == "table1":
            draw_table(data, args.out)
        elif kind == "trajectory":
            draw_trajectory(data, args.out, args.scenes)
        else:
            sys.exit("%s: unknown campaign %r" % (path, kind))
    if args.scenes:
        draw_scenes(args.scenes, args.out)


if __name__ == "__main__":
    main()
