#!/usr/bin/env bash
# Alternating benchmark rounds, impactdem against LAMMPS on the same beds, in
# one sitting (docs/performance.md, "Rounds against LAMMPS"). Absolute figures
# drift with the load of this shared machine: quote the medians and the
# same-round ratios.
# usage: scripts/bench-rounds.sh [ROUNDS=3] [ROUNDS_207K=2] [STEPS=1000]
#   the 20k bed is prepared (then cached) in $BENCH_DIR/b20k, the 207k bed
#   (10 stacked copies of the 20k bed, `bench --grains 207360`) in
#   $BENCH_DIR/b207k ($BENCH_DIR: /tmp/perfbench unless set). Extra bench options (e.g. --pair-kernel avx2) go in
#   $BENCH_ARGS. Each line: what, grains, threads/ranks, particle-steps/s, load.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
bin=${IMPACTDEM:-$here/build/src/impactdem}
dir=${BENCH_DIR:-/tmp/perfbench}
peer=$here/../shared/bench/peer-bench.sh
[ -x "$peer" ] || peer=/work/shared/bench/peer-bench.sh
rounds=${1:-3}
rounds207=${2:-2}
steps=${3:-1000}
load() { cut -d' ' -f1 /proc/loadavg; }
engine() { "$bin" bench --steps "$steps" ${BENCH_ARGS:-} "$@" 2>&1 | tail -1 | awk '{print $1}'; }
lammps() { "$peer" "$1" "$steps" "$2" 2>/dev/null; }
round() {  # grains dir repeats
  for t in 2 1; do
    echo "impactdem $1 $t $(engine --grains "$1" --threads $t --repeats "$3" -o "$2") $(load)"
    echo "lammps    $1 $t $(lammps "$2/bed.lammps.data" $t) $(load)"
  done
}
for r in $(seq "$rounds"); do
  echo "round 20k-$r $(date +%T)"
  round 20736 "$dir/b20k" 3
done
for r in $(seq "$rounds207"); do
  echo "round 207k-$r $(date +%T)"
  round 207360 "$dir/b207k" 1
done
