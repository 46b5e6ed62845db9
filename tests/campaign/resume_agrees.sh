#!/usr/bin/env bash
# A campaign killed (SIGKILL) once its journal holds a finished task, then
# resumed with --resume, ends with the results of an uninterrupted run; and a
# finished campaign of one query per line (8 tasks: 4 lines planned and
# rolled out), extended to two with --resume,
# ends with those of a run of two. The quick Fig. 6 campaign under an
# expansion budget, which fixes its plans.
#   resume_agrees.sh CAMPAIGN WORK_DIR CMAKE SAME_RESULTS_SCRIPT
set -euo pipefail
campaign="$1" work="$2" cmake="$3" compare="$4"
rm -rf "$work" && mkdir -p "$work" && cd "$work"
arguments=(fig6 --quick --iterations 2000 --time 600)
"$campaign" "${arguments[@]}" --out whole.json > /dev/null 2>&1

"$campaign" "${arguments[@]}" --out resumed.json > /dev/null 2>&1 &
run=$!
# The header is line 1; line 2 is the first finished task.
for _ in $(seq 600); do
    [ "$(cat resumed.json.journal 2> /dev/null | wc -l)" -ge 2 ] && break
    sleep 0.05
done
kill -KILL "$run" 2> /dev/null || { echo "the campaign ended before it could be killed"; exit 1; }
wait "$run" 2> /dev/null || true
[ -e resumed.json ] && { echo "the killed campaign wrote its results"; exit 1; }

"$campaign" "${arguments[@]}" --out resumed.json --resume > /dev/null 2> resume.log
grep -E "resuming [1-9][0-9]* finished task" resume.log || { echo "nothing was resumed:"; cat resume.log; exit 1; }
"$cmake" -DONE=whole.json -DTWO=resumed.json "-DAS_RUN=the killed and resumed run" -P "$compare"

"$campaign" "${arguments[@]}" --queries 1 --out extended.json > /dev/null 2>&1
"$campaign" "${arguments[@]}" --out extended.json --resume > /dev/null 2> extend.log
grep -E "resuming 8 finished task" extend.log || { echo "the one-query run was not reused:"; cat extend.log; exit 1; }
"$cmake" -DONE=whole.json -DTWO=extended.json "-DAS_RUN=the run extended from one query per line" -P "$compare"
