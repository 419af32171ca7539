#!/usr/bin/env bash
# Set up if needed, then run the main job: the paper's nine maps through every planner, table and figures.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
.venv/bin/llmastar bench paper --quick --out results/paper "$@"
