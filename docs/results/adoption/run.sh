#!/bin/bash
# Variants of the held-out check: its failures adopted into the planning
# belief (--held-out-adopt), the next tree seeded with the rejected plan
# (--held-out-replay), the reading it passes plans by (--held-out-reading);
# each row beside the row without it on the same seeds. Every run is on an
# expansion budget (--time 900 is only a cap), so its trees and plans do not
# depend on the machine's load; two runs share the machine, one thread each
# (T=2 for two threads: the plans do not depend on it).
# Each output file here is headed by its command.
#   docs/results/adoption/run.sh ROW...    (rows: the names below)
cd "$(dirname "$0")/../../.."
O=docs/results/adoption
peg3d="--scene peg-3d --backend bullet --planner best --particles 12 --queries 20 --rollouts 200 --time 900 --max-expansions 18000"
fived60k="--backend bullet --planner best --particles 10 --queries 10 --rollouts 200 --time 1800 --max-expansions 60000"
fived120k="--backend bullet --planner best --particles 10 --queries 10 --rollouts 200 --time 3600 --max-expansions 120000"
fived="--backend bullet --planner best --particles 10 --queries 10 --rollouts 200 --time 900 --max-expansions 30000"
THREADS=1
. docs/results/bench_row.sh
for row in "$@"; do
  case $row in
    peg3d-n12-heldout50-18k)        bench_row $row $peg3d --held-out 50 --held-out-min 0.96 ;;
    peg3d-n12-heldout50-adopt3-18k) bench_row $row $peg3d --held-out 50 --held-out-min 0.96 --held-out-adopt 3 ;;
    peg3d-n12-noise1.3-wilson-adopt3-18k)
      bench_row $row $peg3d --set planner.noise_scale=1.3 --held-out 50 --held-out-min 0.96 --held-out-confidence 0.95 --held-out-adopt 3 ;;
    peg-5d-heldout50-30k)           bench_row $row --scene peg-5d $fived --held-out 50 --held-out-min 0.96 ;;
    peg-5d-heldout50-adopt3-30k)    bench_row $row --scene peg-5d $fived --held-out 50 --held-out-min 0.96 --held-out-adopt 3 ;;
    peg-5d-heldout50-executed-30k)
      bench_row $row --scene peg-5d $fived --held-out 50 --held-out-min 0.96 --held-out-reading as-executed ;;
    peg-5d-noise1.15-heldout50-30k)
      bench_row $row --scene peg-5d $fived --set planner.noise_scale=1.15 --held-out 50 --held-out-min 0.96 ;;
    peg-5d-heldout50-hold0.8-30k)
      bench_row $row --scene peg-5d $fived --set planner.goal_hold_s=0.8 --held-out 50 --held-out-min 0.96 ;;
    peg-5d-30k)                     bench_row $row --scene peg-5d $fived ;;
    peg-5d-polar-30k)               bench_row $row --scene peg-5d $fived --set 'planner.belief_sampling="polar"' ;;
    peg-5d-polar-heldout50-executed-hold0.8-60k)
      bench_row $row --scene peg-5d $fived60k --set 'planner.belief_sampling="polar"' --set planner.goal_hold_s=0.8 \
        --held-out 50 --held-out-min 0.96 --held-out-reading as-executed ;;
    peg-5d-polar-heldout200-executed-hold0.8-adopt3-replay-60k)
      bench_row $row --scene peg-5d $fived60k --set 'planner.belief_sampling="polar"' --set planner.goal_hold_s=0.8 \
        --held-out 200 --held-out-min 0.96 --held-out-reading as-executed --held-out-adopt 3 --held-out-replay ;;
    puzzle-5d-polar-heldout50-executed-hold0.8-60k)
      bench_row $row --scene puzzle-5d $fived60k --set 'planner.belief_sampling="polar"' --set planner.goal_hold_s=0.8 \
        --held-out 50 --held-out-min 0.96 --held-out-reading as-executed ;;
    peg-5d-hold0.8-30k)             bench_row $row --scene peg-5d $fived --set planner.goal_hold_s=0.8 ;;
    peg-5d-heldout50-executed-hold0.8-60k)
      bench_row $row --scene peg-5d $fived60k --set planner.goal_hold_s=0.8 --held-out 50 --held-out-min 0.96 --held-out-reading as-executed ;;
    peg-5d-heldout200-executed-hold0.8-60k)
      bench_row $row --scene peg-5d $fived60k --set planner.goal_hold_s=0.8 --held-out 200 --held-out-min 0.96 --held-out-reading as-executed ;;
    puzzle-5d-heldout200-executed-hold0.8-60k)
      bench_row $row --scene puzzle-5d $fived60k --set planner.goal_hold_s=0.8 --held-out 200 --held-out-min 0.96 --held-out-reading as-executed ;;
    peg-5d-preset-robust-1query)    bench_row $row --preset robust --scene peg-5d --backend bullet --queries 1 --rollouts 0 ;;
    peg-5d-heldout200-executed-hold0.8-adopt3-replay-60k)
      bench_row $row --scene peg-5d $fived60k --set planner.goal_hold_s=0.8 --held-out 200 --held-out-min 0.96 --held-out-reading as-executed \
        --held-out-adopt 3 --held-out-replay ;;
    puzzle-5d-heldout200-executed-hold0.8-adopt3-replay-60k)
      bench_row $row --scene puzzle-5d $fived60k --set planner.goal_hold_s=0.8 --held-out 200 --held-out-min 0.96 --held-out-reading as-executed \
        --held-out-adopt 3 --held-out-replay ;;
    peg-5d-heldout50-executed-hold0.8-120k)
      bench_row $row --scene peg-5d $fived120k --set planner.goal_hold_s=0.8 --held-out 50 --held-out-min 0.96 --held-out-reading as-executed ;;
    peg-5d-heldout50-executed-hold0.8-adopt3-replay-60k)
      bench_row $row --scene peg-5d $fived60k --set planner.goal_hold_s=0.8 --held-out 50 --held-out-min 0.96 --held-out-reading as-executed \
        --held-out-adopt 3 --held-out-replay ;;
    peg-5d-heldout50-adopt3-replay-30k)
      bench_row $row --scene peg-5d $fived --held-out 50 --held-out-min 0.96 --held-out-adopt 3 --held-out-replay ;;
    puzzle-5d-heldout50-executed-hold0.8-60k)
      bench_row $row --scene puzzle-5d $fived60k --set planner.goal_hold_s=0.8 --held-out 50 --held-out-min 0.96 --held-out-reading as-executed ;;
    puzzle-5d-heldout50-30k)        bench_row $row --scene puzzle-5d $fived --held-out 50 --held-out-min 0.96 ;;
    puzzle-5d-heldout50-adopt3-30k) bench_row $row --scene puzzle-5d $fived --held-out 50 --held-out-min 0.96 --held-out-adopt 3 ;;
    *) echo "unknown row $row" >&2; exit 2 ;;
  esac
done
