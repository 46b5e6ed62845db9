# usage: levers.sh NAME QUERIES "SCENES" SET-ARGS...
cd /work/main
name=$1; q=$2; scenes=$3; shift 3
out=docs/results/planner-power-2/levers/$name
mkdir -p $out
for s in $scenes; do
  [ -f $out/$s.json ] && continue
  build/examples/aobest-bench --scene $s --backend bullet --planner best --particles 10 --queries $q --time 60 --threads 2 \
    "$@" --json $out/$s.json > $out/$s.txt 2>&1
done
