#!/usr/bin/env bash
# Set up what the main job needs if not done yet, then run it: the paper's nine maps through every planner,
# each map's rows printed as the map finishes, then the whole table and the figures.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh main
.venv/bin/llmastar bench paper --quick --out results/paper "$@"
