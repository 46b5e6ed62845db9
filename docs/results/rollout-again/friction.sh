#!/bin/bash
# The stored Table I plans (table1-spread.json.gz) rolled out again at other
# friction coefficients: Bullet's own rigid contact (no spread) and Simbody.
# Each output file here is headed by its command. About 10 min on 2 cores.
cd "$(dirname "$0")/../../.."
R=build/examples/aobest-rollout
F=docs/results/table1-spread.json.gz
O=docs/results/rollout-again
run() { local name=$1; shift; { echo "\$ aobest-rollout $F $*"; $R $F "$@"; } > $O/$name.txt 2>&1; }
for mu in 0.1 0.5; do
  run peg-5d-ao-best-bullet-nominal-mu$mu --line peg-5d/ao-best --evaluation bullet-100 --rollouts 30 --set 'contact_spread={}' --set contact.friction=$mu --threads 2
done
for mu in 0 0.1; do
  run peg-5d-ao-best-simbody-10-mu$mu --line peg-5d/ao-best --evaluation simbody-100 --rollouts 10 --set contact.friction=$mu --threads 2
  run rail-3d-ao-best-simbody-10-mu$mu --line rail-3d/ao-best --evaluation simbody-100 --rollouts 10 --set contact.friction=$mu --threads 2
done
