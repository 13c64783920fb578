#!/usr/bin/env bash
# The settling study at the paper's scale (docs/validation.md
# "How long to settle the paper bed"): the paper bed of scripts/paper-fig5.sh
# (WORK_DIR/bed; the study's was made with SETTLE_STEPS=30000, the paper's
# settling) settled on to K × 3·10⁴ steps for each K given (ascending), each
# longer bed continued from the one before
# (`run --resume --set settle.steps=N`, docs/bed.md "Settling a bed
# further": the same bytes as a bed settled that long from the start), and
# the 11.3 g projectile at 1.73 m/s on each, until the rest rule ends it.
#   usage: scripts/paper-settling.sh WORK_DIR [THREADS=2] [K...=2 4]
# Writes WORK_DIR/settle/bed<K>x and WORK_DIR/settle/u1.73-<K>x; a killed
# bed is resumed, a killed impact run again from its bed. Then each bed's
# summary, provenance and report and each impact's series, summary and
# provenance go to data/paper-fig5/settling/.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
bin=${IMPACTDEM:-$here/build/src/impactdem}
work=${1:?usage: scripts/paper-settling.sh WORK_DIR [THREADS] [K...]}
threads=${2:-2}
shift $(( $# < 2 ? $# : 2 ))
factors=("$@")
[ ${#factors[@]} -gt 0 ] || factors=(2 4)
base_steps=30000   # the paper's settle steps
settled() { sed -n 's/.*"settle_steps": *\([0-9]*\).*/\1/p' "$1/summary.json"; }
[ -f "$work/bed/summary.json" ] || { echo "no settled paper bed in $work/bed: run scripts/paper-fig5.sh $work first" >&2; exit 2; }
data=$here/data/paper-fig5/settling
mkdir -p "$work/settle" "$data"
prev=$work/bed
for k in "${factors[@]}"; do
  steps=$((base_steps * k))
  bed=$work/settle/bed${k}x
  if [ "$(settled "$prev")" -gt "$steps" ]; then
    echo "$prev is settled for $(settled "$prev") steps, more than $steps: give K in ascending order, from a bed settled no longer" >&2
    exit 2
  fi
  if ! grep -q "\"settle_steps\": $steps" "$bed/summary.json" 2>/dev/null; then
    [ -d "$bed" ] || cp -a "$prev" "$bed"   # the shorter bed (or the same one), settled on in place
    [ "$(settled "$bed")" = "$steps" ] ||
      "$bin" run "$here/scenes/paper.toml" -o "$bed" --threads "$threads" --resume --set "settle.steps=$steps"
  fi
  run=$work/settle/u1.73-${k}x
  if ! grep -q '"completed"' "$run/summary.json" 2>/dev/null; then
    rm -rf "$run" && mkdir -p "$run" && cp -al "$bed" "$run/bed"
    "$bin" run "$here/scenes/paper-impact.toml" -o "$run" --threads "$threads" -q \
      --set projectile.speed=1.73 --set "settle.steps=$steps" > "$run/run.log" 2>&1
  fi
  mkdir -p "$data/bed${k}x" "$data/u1.73-${k}x"
  cp "$bed/summary.json" "$bed/provenance.json" "$bed/bed_report.md" "$data/bed${k}x/"
  cp "$run/series.csv" "$run/summary.json" "$run/provenance.json" "$data/u1.73-${k}x/"
  prev=$bed
done
