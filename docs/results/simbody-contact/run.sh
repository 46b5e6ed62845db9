#!/bin/bash
# Table I's stored AO-B-EST plans (table1-spread.json.gz, made in Bullet)
# rolled out in Simbody: with the nominal grasp, with other compliant-contact
# settings, and judged later (--hold: the last set point held S s more). Rollouts do not
# depend on the machine's load. Each output file is headed by its command.
#   docs/results/simbody-contact/run.sh ROW...   (rows: the names below)
# The *-trace.txt files are trace_nominal.py's, headed by their command.
cd "$(dirname "$0")/../../.."
R=build/examples/aobest-rollout
F=docs/results/table1-spread.json.gz
O=docs/results/simbody-contact
run() { local name=$1; shift; { echo "\$ aobest-rollout $F $*"; $R $F "$@"; } > $O/$name.txt 2>&1; }
for row in "$@"; do
  case $row in
    rail-3d-nominal)  run $row --line rail-3d/ao-best --evaluation simbody-100 --rollouts 1 --threads 1 \
                        --set noise.translation_sigma_m=0 --set noise.rotation_sigma_rad=0 ;;
    peg-5d-nominal)   run $row --line peg-5d/ao-best --evaluation simbody-100 --rollouts 1 --threads 1 \
                        --set noise.translation_sigma_m=0 --set noise.rotation_sigma_rad=0 ;;
    puzzle-5d-nominal) run $row --line puzzle-5d/ao-best --evaluation simbody-100 --rollouts 1 --threads 1 \
                        --set noise.translation_sigma_m=0 --set noise.rotation_sigma_rad=0 ;;
    rail-3d-nominal-bullet|peg-5d-nominal-bullet|puzzle-5d-nominal-bullet)
                      run $row --line ${row%-nominal-bullet}/ao-best --evaluation bullet-100 --rollouts 1 --threads 1 \
                        --set noise.translation_sigma_m=0 --set noise.rotation_sigma_rad=0 --set 'contact_spread={}' ;;
    peg-5d-nominal-hold2) run $row --line peg-5d/ao-best --evaluation simbody-100 --rollouts 1 --threads 1 \
                        --set noise.translation_sigma_m=0 --set noise.rotation_sigma_rad=0 --hold 2 ;;
    rail-3d-nominal-step0.25ms) run $row --line rail-3d/ao-best --evaluation simbody-100 --rollouts 1 --threads 1 \
                        --set noise.translation_sigma_m=0 --set noise.rotation_sigma_rad=0 --set time_step_s=0.00025 ;;
    rail-3d-nominal-E3e7-step0.25ms|peg-5d-nominal-E3e7-step0.25ms|puzzle-5d-nominal-E3e7-step0.25ms)
                      run $row --line ${row%-nominal-E3e7-step0.25ms}/ao-best --evaluation simbody-100 --rollouts 1 --threads 1 \
                        --set noise.translation_sigma_m=0 --set noise.rotation_sigma_rad=0 --set time_step_s=0.00025 \
                        --set contact.simbody.elastic_modulus_Pa=3e7 ;;
    peg-5d-nominal-E3e7-step0.25ms-hold2) run $row --line peg-5d/ao-best --evaluation simbody-100 --rollouts 1 --threads 1 \
                        --set noise.translation_sigma_m=0 --set noise.rotation_sigma_rad=0 --set time_step_s=0.00025 \
                        --set contact.simbody.elastic_modulus_Pa=3e7 --hold 2 ;;
    rail-3d-nominal-E3e8-step0.1ms) run $row --line rail-3d/ao-best --evaluation simbody-100 --rollouts 1 --threads 1 \
                        --set noise.translation_sigma_m=0 --set noise.rotation_sigma_rad=0 --set time_step_s=0.0001 \
                        --set contact.simbody.elastic_modulus_Pa=3e8 ;;
    rail-3d-step0.25ms) run $row --line rail-3d/ao-best --evaluation simbody-100 --rollouts 10 --threads 1 \
                        --set time_step_s=0.00025 ;;
    rail-3d-E3e7-step0.25ms) run $row --line rail-3d/ao-best --evaluation simbody-100 --rollouts 10 --threads 1 \
                        --set contact.simbody.elastic_modulus_Pa=3e7 --set time_step_s=0.00025 ;;
    peg-5d-E3e7-step0.25ms) run $row --line peg-5d/ao-best --evaluation simbody-100 --rollouts 10 --threads 1 \
                        --set contact.simbody.elastic_modulus_Pa=3e7 --set time_step_s=0.00025 ;;
    rail-3d-hold2|peg-5d-hold2|puzzle-5d-hold2|peg-5d-wide-hold2)
                      run $row --line ${row%-hold2}/ao-best --evaluation simbody-100 --rollouts 30 --threads 1 --hold 2 ;;
    peg-5d-hold5)     run $row --line peg-5d/ao-best --evaluation simbody-100 --rollouts 30 --threads 1 --hold 5 ;;
    peg-5d-bullet-hold2) run $row --line peg-5d/ao-best --evaluation bullet-100 --rollouts 30 --threads 1 --hold 2 ;;
    *) echo "unknown row $row" >&2; exit 2 ;;
  esac
done
