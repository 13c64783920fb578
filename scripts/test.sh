#!/usr/bin/env bash
# Dependencies (skipped when present), build, and the whole CTest suite
# (labels: unit, validation). Pass a label to run one tier: scripts/test.sh unit
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup-deps.sh
bash scripts/build.sh
if [ $# -gt 0 ]; then
  ctest --test-dir build --output-on-failure -j "$(nproc)" -L "$1"
else
  ctest --test-dir build --output-on-failure -j "$(nproc)"
fi
