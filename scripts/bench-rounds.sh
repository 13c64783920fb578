#!/usr/bin/env bash
# Alternating benchmark rounds, impactdem against LAMMPS on the same beds, in
# one session (docs/performance.md). Absolute figures drift with the load of
# this shared machine: quote the medians and the same-round ratios.
# usage: scripts/bench-rounds.sh [ROUNDS=3] [PAPER_BED_CHECKPOINT]
#   the 20k bed is prepared (then cached) in /tmp/perfbench/b20k; with a
#   checkpoint of `impactdem run scenes/paper.toml` (RUN/checkpoint.bin) it
#   also runs two rounds on the 207k bed, on 2 cores.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
bin=${IMPACTDEM:-$here/build/src/impactdem}
peer=$here/../shared/bench/peer-bench.sh
[ -x "$peer" ] || peer=/work/shared/bench/peer-bench.sh
rounds=${1:-3}
paper=${2:-}
median() { "$bin" bench "$@" 2>&1 | tail -1 | awk '{print $1}'; }
for r in $(seq "$rounds"); do
  echo "round $r $(date +%T) load $(cut -d' ' -f1 /proc/loadavg)"
  echo "impactdem 20k 2 threads $(median --grains 20736 --steps 1000 --threads 2 -o /tmp/perfbench/b20k)"
  echo "lammps    20k 2 ranks   $("$peer" /tmp/perfbench/b20k/bed.lammps.data 1000 2 2>/dev/null)"
  echo "impactdem 20k 1 thread  $(median --grains 20736 --steps 1000 --threads 1 -o /tmp/perfbench/b20k)"
  echo "lammps    20k 1 rank    $("$peer" /tmp/perfbench/b20k/bed.lammps.data 1000 1 2>/dev/null)"
done
if [ -n "$paper" ]; then
  for r in 1 2; do
    echo "round 207k-$r $(date +%T) load $(cut -d' ' -f1 /proc/loadavg)"
    echo "impactdem 207k 2 threads $(median --bed "$paper" --steps 1000 --threads 2 -o /tmp/perfbench/b207k)"
    echo "lammps    207k 2 ranks   $("$peer" /tmp/perfbench/b207k/bed.lammps.data 1000 2 2>/dev/null)"
  done
fi
