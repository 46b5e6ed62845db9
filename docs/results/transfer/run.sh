#!/bin/bash
# Plans made on Bullet, rolled out in Simbody (the "robot" of the Table I
# analog): AO-B-EST with N = 10 and the contact spread of Table I, 8 queries
# on an expansion budget (--time 900 is only a cap), so that the trees and
# plans do not depend on the machine's load; 30 Simbody rollouts per plan.
# Each row beside the others on the same seeds. Each output file here is
# headed by its command.
#   docs/results/transfer/run.sh ROW...    (rows: the names below)
cd "$(dirname "$0")/../../.."
O=docs/results/transfer
table1='contact_spread={"friction":[0.1,0.3],"stiffness_N_per_m":[1e5,1e6],"damping_Ns_per_m":[50,500]}'
stiff='contact_spread={"friction":[0.2,0.5],"stiffness_N_per_m":[1e5,1e7],"damping_Ns_per_m":[50,500]}'
transfer="--backend bullet --eval-backend simbody --planner ao-best --particles 10 --queries 8 --time 900 --max-expansions 20000 --rollouts 30"
check="--held-out 50 --held-out-min 0.96 --held-out-reading as-executed"
THREADS=2
. docs/results/bench_row.sh
for row in "$@"; do
  case $row in
    peg-5d-spread-table1)             bench_row $row --scene peg-5d $transfer --set "$table1" ;;
    peg-5d-spread-stiff-friction)     bench_row $row --scene peg-5d $transfer --set "$stiff" ;;
    peg-5d-spread-table1-heldout50)   bench_row $row --scene peg-5d $transfer --set "$table1" $check ;;
    peg-5d-spread-table1-hold2)       bench_row $row --scene peg-5d $transfer --set "$table1" --set planner.goal_hold_s=2 ;;
    peg-5d-spread-table1-heldout50-hold2)
      bench_row $row --scene peg-5d $transfer --set "$table1" --set planner.goal_hold_s=2 $check ;;
    puzzle-5d-spread-table1)          bench_row $row --scene puzzle-5d $transfer --set "$table1" ;;
    puzzle-5d-spread-table1-heldout50-hold2)
      bench_row $row --scene puzzle-5d $transfer --set "$table1" --set planner.goal_hold_s=2 $check ;;
    *) echo "unknown row $row" >&2; exit 2 ;;
  esac
done
