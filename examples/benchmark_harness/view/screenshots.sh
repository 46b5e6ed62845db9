#!/usr/bin/env bash
# The viewer's figures: for Peg-3D, Puzzle-5D and Rail-3D (or the SCENEs
# given), plans the scene with aobest-plan (AO-B-EST on Bullet; the next
# seed when a budget ends without a plan), writes the plan's page with aobest-view (50 fresh grasps)
# and screenshots it in headless chromium at the start, the middle and the
# end of the motion: OUT/SCENE-t0.png, -t1.png, -t2.png (800 x 500). The
# plans are kept beside the figures, metadata and controls only
# (OUT/plans/SCENE.json), so that `aobest-view --plan` makes any page again.
#
# With --view, one screenshot of a kept plan's page at a linked view (a
# close-up: the URL's t, camera, target, contacts, as the page's "link"
# button writes them): OUT/NAME.png of PLAN's page opened at #FRAGMENT.
#
#   examples/benchmark_harness/view/screenshots.sh [BUILD_DIR (build)] [OUT (docs/figures/viewer)] [SCENE...]
#   examples/benchmark_harness/view/screenshots.sh BUILD_DIR OUT --view PLAN.json NAME 'FRAGMENT'
set -euo pipefail
cd "$(dirname "$0")/../../.."
build=${1:-build}
out=${2:-docs/figures/viewer}
shift $(($# < 2 ? $# : 2))
only=" $* "
command -v chromium >/dev/null || { echo "screenshots.sh: needs chromium (bash cmake/install-deps.sh)" >&2; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
shoot() {  # PNG URL
    chromium --headless --no-sandbox --disable-gpu --use-angle=swiftshader --enable-unsafe-swiftshader \
        --hide-scrollbars --window-size=800,500 --screenshot="$1" "$2" 2>/dev/null
}

if [ "${1:-}" = "--view" ]; then
    [ $# -eq 4 ] || { echo "screenshots.sh: --view takes PLAN.json NAME FRAGMENT" >&2; exit 2; }
    mkdir -p "$out"
    "$build/examples/aobest-view" --plan "$2" --fresh 50 --threads 2 --html "$work/view.html"
    shoot "$out/$3.png" "file://$work/view.html#$4"
    echo "$out/$3.png: $2 at #$4"
    exit 0
fi

mkdir -p "$out/plans"

# scene, AO-B-EST budget in seconds, the seeds to try. Rail-3D is rarely
# solved within a minute (docs/benchmarks.md); its first seeds are two of
# the queries that docs/results/fig4.json shows solved, then 1 to 3.
for spec in "peg-3d 20 1 2 3" "puzzle-5d 60 1 2 3" "rail-3d 60 3724366173431981953 12824120322517193 1 2 3"; do
    read -r scene budget seeds <<<"$spec"
    [ "$only" = "  " ] || [[ "$only" == *" $scene "* ]] || continue
    planned=""
    for seed in $seeds; do
        if "$build/examples/aobest-plan" "examples/scenes/$scene.json" --backend bullet --planner ao-best \
            --time "$budget" --seed "$seed" --threads 2 --out "$work/$scene"; then
            planned=yes
            break
        fi
    done
    [ -n "$planned" ] || { echo "screenshots.sh: no $scene plan with seeds $seeds" >&2; exit 1; }
    python3 - "$work/$scene.json" "$out/plans/$scene.json" <<'EOF'
import json, sys
plan = json.load(open(sys.argv[1]))
plan["metadata"].pop("scene_file", None)  # a path of this machine; the scene is a shipped one
with open(sys.argv[2], "w") as f:
    json.dump({"metadata": plan["metadata"], "controls": plan["controls"]}, f, indent=1)
    f.write("\n")
EOF
    "$build/examples/aobest-view" --plan "$out/plans/$scene.json" --fresh 50 --threads 2 --html "$work/$scene.html"
    duration=$(python3 -c 'import json, sys; print(json.load(open(sys.argv[1]))["metadata"]["duration_s"])' "$work/$scene.json")
    i=0
    for t in 0 $(python3 -c "print($duration / 2, $duration)"); do
        shoot "$out/$scene-t$i.png" "file://$work/$scene.html#t=$t"
        echo "$out/$scene-t$i.png: t = $t s"
        i=$((i + 1))
    done
done
