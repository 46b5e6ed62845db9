#!/bin/bash
# The stored Table I Peg-5D AO-B-EST plans (table1-spread.json.gz) judged at
# their end and with the set point held 0.8 s and 2 s longer (--hold), in
# Bullet with the planner's contact spread (the stored bullet-100
# evaluation's grasps) and in Bullet's own rigid contact. Each output file
# here is headed by its command. About 10 min on one core.
cd "$(dirname "$0")/../../.."
R=build/examples/aobest-rollout
F=docs/results/table1-spread.json.gz
O=docs/results/rollout-again
run() { local name=$1; shift; { echo "\$ aobest-rollout $F $*"; $R $F "$@"; } > $O/$name.txt 2>&1; }
line="--line peg-5d/ao-best --evaluation bullet-100 --threads 1"
run peg-5d-ao-best-bullet-50 $line --rollouts 50
run peg-5d-ao-best-bullet-50-hold0.8 $line --rollouts 50 --hold 0.8
run peg-5d-ao-best-bullet-50-hold2 $line --rollouts 50 --hold 2
run peg-5d-ao-best-bullet-nominal-30 $line --rollouts 30 --set 'contact_spread={}'
run peg-5d-ao-best-bullet-nominal-30-hold0.8 $line --rollouts 30 --set 'contact_spread={}' --hold 0.8
