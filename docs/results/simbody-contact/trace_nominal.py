#!/usr/bin/env python3
"""One stored Table I plan, the nominal grasp, in Bullet and in Simbody.

Writes the scene with no grasp noise and the plan of one campaign query as a
plan file, replays it with aobest-view on both engines (each page carries
the replayed poses at 200 Hz) and prints the part's x, z and tilt beside the
set point's, every 0.15 s.

  docs/results/simbody-contact/trace_nominal.py SCENE LINE QUERY [DWELL_S]
  e.g.  ... rail-3d rail-3d/ao-best 8
DWELL_S > 0 holds the plan's last set point that many seconds more.
"""
import gzip, json, math, os, re, subprocess, sys, tempfile

root = os.path.dirname(os.path.abspath(__file__)) + "/../../.."
scene, line, query = sys.argv[1], sys.argv[2], int(sys.argv[3])
dwell_s = float(sys.argv[4]) if len(sys.argv) > 4 else 0.0
build = root + "/build"
campaign = json.load(gzip.open(root + "/docs/results/table1-spread.json.gz"))
scene_name, planner = line.split("/")
group = next(g for g in campaign["groups"] if g["scene"] == scene_name and g["planner"] == planner)
q = group["queries"][query]
work = tempfile.mkdtemp()
file = json.load(open(f"{root}/examples/scenes/{scene}.json"))
file["noise"] = {"translation_sigma_m": 0.0, "rotation_sigma_rad": 0.0}
json.dump(file, open(f"{work}/scene.json", "w"))
plan = {"metadata": {"scene": scene, "backend": "bullet", "planner": planner, "particles": "1", "seed": str(q["seed"]),
                     "cost": str(q["cost"]), "duration_s": str(q["plan_duration_s"]), "rate_hz": "200",
                     "rollout_success": "0", "scene_file": f"{work}/scene.json"},
        "controls": q["controls"] + ([[0, 0, 0, 0, 0, 0, dwell_s]] if dwell_s > 0 else [])}
json.dump(plan, open(f"{work}/plan.json", "w"))
pages = {}
for engine in ("bullet", "simbody"):
    out = subprocess.run([f"{build}/examples/aobest-view", "--plan", f"{work}/plan.json", "--backend", engine,
                          "--fresh", "1", "--threads", "1", "--html", f"{work}/{engine}.html"],
                         capture_output=True, text=True, check=True).stdout
    print(out.splitlines()[0])
    html = open(f"{work}/{engine}.html").read()
    pages[engine] = json.loads(re.search(r'<script type="application/json" id="[^"]*">(.*?)</script>', html, re.S).group(1))

unit = pages["bullet"]["position_unit_m"] * 1000.0  # mm

def pose(p):
    x, y, z, qw, qx, qy, qz = p
    return f"x {x * unit:6.2f} z {z * unit:6.2f} tilt {2 * math.atan2(qy, qw):7.4f}"

goal = pages["bullet"]["goal"]["pose"]["position_m"]
print(f"goal: x {goal[0] * 1000:.2f} mm, z {goal[2] * 1000:.2f} mm, ball radius "
      f"{pages['bullet']['goal']['radius_m'] * 1000:.1f} mm; positions in mm, tilt in rad")
samples = len(pages["bullet"]["set_point"])
for k in list(range(0, samples, 30)) + [samples - 1]:
    print(f"{k / 200:5.2f} s  set point {pose(pages['bullet']['set_point'][k])} | part in Bullet "
          f"{pose(pages['bullet']['planning']['poses'][k][0:7])} | in Simbody "
          f"{pose(pages['simbody']['planning']['poses'][k][0:7])}")
