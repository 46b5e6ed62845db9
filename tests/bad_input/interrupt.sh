#!/usr/bin/env bash
# Ctrl-C while a tool plans: SIGINT two seconds into a 60 s search stops it
# at the next expansion (a few milliseconds here; the guard allows 3 s for a
# loaded machine), with status 130, and nothing written (no output file, no
# FILE.partial).
#   interrupt.sh WORK_DIR COMMAND... (the command writes into WORK_DIR)
set -uo pipefail
work="$1"
shift
rm -rf "$work" && mkdir -p "$work"
"$@" > "$work.stdout" 2> "$work.stderr" &
run=$!
sleep 2
kill -0 "$run" 2> /dev/null || { echo "the tool ended before the signal:"; cat "$work.stderr"; exit 1; }
kill -INT "$run"
signalled=$(date +%s%N)
wait "$run"
status=$?
took_ms=$((($(date +%s%N) - signalled) / 1000000))
cat "$work.stderr"
echo "exit status $status, $took_ms ms after SIGINT"
[ "$status" -eq 130 ] || { echo "FAIL: exit status $status, not 130"; exit 1; }
[ "$took_ms" -lt 3000 ] || { echo "FAIL: it took $took_ms ms to stop"; exit 1; }
grep -q "interrupted" "$work.stderr" || { echo "FAIL: it did not say it was interrupted"; exit 1; }
written=$(ls -A "$work")
[ -z "$written" ] || { echo "FAIL: it wrote $written"; exit 1; }
