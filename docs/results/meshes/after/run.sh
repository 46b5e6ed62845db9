cd /work/main
for s in round-peg-5d round-peg-3d; do
  [ -f docs/results/meshes/after/$s.json ] && continue
  build/examples/aobest-bench --scene-file examples/scenes/$s.json --backend bullet --planner best \
    --particles 10 --queries 20 --time 60 --rollouts 200 --threads 2 --json docs/results/meshes/after/$s.json \
    > docs/results/meshes/after/$s.txt 2>&1
done
echo done > /tmp/meshes-after.done
