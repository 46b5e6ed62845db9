cd /work/main
for s in peg-3d peg-5d puzzle-3d puzzle-5d peg-3d-wide peg-5d-wide rail-3d; do
  [ -f docs/results/planner-power-2/after/$s.json ] && continue
  build/examples/aobest-bench --scene $s --backend bullet --planner best --particles 10 --queries 20 --time 60 --threads 2 \
    --json docs/results/planner-power-2/after/$s.json > docs/results/planner-power-2/after/$s.txt 2>&1
done
echo done > /tmp/after.done
