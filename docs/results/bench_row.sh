# Sourced by the results scripts that run aobest-bench rows: `bench_row NAME
# ARGS...` runs aobest-bench with ARGS on $THREADS threads (T=... overrides)
# and writes $O/NAME.json, and $O/NAME.txt headed by the command, quoted so
# that it can be pasted into a shell. B=... runs another build's aobest-bench.
B=${B:-build/examples/aobest-bench}
bench_row() {
  local name=$1; shift
  local args=("$@" --threads "${T:-$THREADS}" --json "$O/$name.json")
  { echo "\$ aobest-bench ${args[*]@Q}"; "$B" "${args[@]}"; } > "$O/$name.txt" 2>&1
}
