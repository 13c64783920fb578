#!/usr/bin/env bash
# Fresh machine → dependencies, build, and the main job on its built-in default.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup-deps.sh
bash scripts/build.sh
./build/src/impactdem contact -o out/contact-report
echo "report: out/contact-report/report.md"
