#!/bin/bash
# The stored Table I plans (table1-spread.json.gz) rolled out again; each
# output file here is headed by its command. About 45 min on 2 cores.
cd "$(dirname "$0")/../../.."
R=build/examples/aobest-rollout
F=docs/results/table1-spread.json.gz
O=docs/results/rollout-again
run() { local name=$1; shift; { echo "\$ aobest-rollout $F $*"; $R $F "$@"; } > $O/$name.txt 2>&1; }
for line in peg-5d puzzle-5d rail-3d peg-5d-wide; do
  run $line-ao-best-bullet-nominal --line $line/ao-best --evaluation bullet-100 --set 'contact_spread={}' --threads 2
done
run peg-5d-ao-best-simbody-30 --line peg-5d/ao-best --evaluation simbody-100 --rollouts 30 --threads 2
run peg-5d-ao-best-simbody-30-part2.5 --line peg-5d/ao-best --evaluation simbody-100 --rollouts 30 --set contact.simbody.part_facet_m=0.0025 --threads 2
run peg-5d-ao-best-simbody-30-part1.25 --line peg-5d/ao-best --evaluation simbody-100 --rollouts 30 --set contact.simbody.part_facet_m=0.00125 --threads 2
run peg-5d-ao-best-simbody-30-part2.5-env2.5 --line peg-5d/ao-best --evaluation simbody-100 --rollouts 30 --set contact.simbody.part_facet_m=0.0025 --set contact.simbody.environment_facet_m=0.0025 --threads 2
run rail-3d-ao-best-simbody-30 --line rail-3d/ao-best --evaluation simbody-100 --rollouts 30 --threads 2
run rail-3d-ao-best-simbody-30-part2.5-env2.5 --line rail-3d/ao-best --evaluation simbody-100 --rollouts 30 --set contact.simbody.part_facet_m=0.0025 --set contact.simbody.environment_facet_m=0.0025 --threads 2
run peg-5d-ao-best-bullet-100-as-stored --line peg-5d/ao-best --evaluation bullet-100 --threads 2
