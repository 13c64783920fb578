#!/usr/bin/env bash
# The paper's Fig. 5 at the paper's scale (docs/validation.md): the 11.3 g
# projectile at the paper's five speeds into the paper bed of
# scenes/paper-impact.toml, each run until the rest rule ends it.
#   usage: scripts/paper-fig5.sh WORK_DIR [JOBS=1] [THREADS=2] [SPEEDS...]
# WORK_DIR/bed is the settled paper bed: prepared by the first run if absent
# (≈ 25 min on one core), or resumed if killed. Each speed runs in
# WORK_DIR/u<speed>/ (its bed/ a hard-linked copy of WORK_DIR/bed, so the
# runs can go side by side); a killed speed is run again from the bed.
# JOBS speeds run at once (GNU parallel), THREADS threads each;
# SETTLE_STEPS=N (environment) settles the bed for N steps instead of the
# scenes' 6·10⁴ (data/paper-fig5 holds the runs on the paper's 3·10⁴:
# SETTLE_STEPS=30000). FIG5_DATA=DIR copies the runs to DIR instead of
# data/paper-fig5. Then each
# finished run's series.csv, summary.json and provenance.json are copied to
# data/paper-fig5/u<speed>/ and `impactdem fit data/paper-fig5` writes the
# report there (fits.json: depth_linear_drag is the model fitted to D(u0)).
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
bin=${IMPACTDEM:-$here/build/src/impactdem}
work=${1:?usage: scripts/paper-fig5.sh WORK_DIR [JOBS] [THREADS] [SPEEDS...]}
jobs=${2:-1}
threads=${3:-2}
shift $(( $# < 3 ? $# : 3 ))
speeds=("$@")
[ ${#speeds[@]} -gt 0 ] || speeds=(1.73 0.80 1.19 1.49 0.00)
scene=$here/scenes/paper-impact.toml
settle=(); [ -n "${SETTLE_STEPS:-}" ] && settle=(--set "settle.steps=$SETTLE_STEPS")
data=${FIG5_DATA:-$here/data/paper-fig5}
mkdir -p "$work"

# The bed, once: a bed-only run of the impact scene's bed (scenes/paper.toml
# is the same bed; docs/bed.md).
if ! [ -f "$work/bed/summary.json" ]; then
  resume=(); [ -f "$work/bed/checkpoint.bin" ] && resume=(--resume)
  "$bin" run "$here/scenes/paper.toml" -o "$work/bed" --threads "$threads" "${resume[@]}" "${settle[@]}"
fi

run_speed() {  # $1: u0 [m/s]
  local dir=$work/u$1
  if [ -f "$dir/summary.json" ] && grep -q '"completed"' "$dir/summary.json"; then return 0; fi
  rm -rf "$dir" && mkdir -p "$dir" && cp -al "$work/bed" "$dir/bed"
  "$bin" run "$scene" -o "$dir" --threads "$threads" -q --set "projectile.speed=$1" ${SETTLE_STEPS:+--set settle.steps=$SETTLE_STEPS} \
    > "$dir/run.log" 2>&1
}
export -f run_speed
export bin scene work threads SETTLE_STEPS
parallel --line-buffer -j "$jobs" run_speed ::: "${speeds[@]}"

for u in "${speeds[@]}"; do
  mkdir -p "$data/u$u"
  cp "$work/u$u/series.csv" "$work/u$u/summary.json" "$work/u$u/provenance.json" "$data/u$u/"
done
"$bin" fit "$data"
