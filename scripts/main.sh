#!/usr/bin/env bash
# Set up what the main job needs if not done yet, then run it: the paper's nine maps through every planner,
# each map's rows printed as the map finishes, then the whole table and the figures.
# On a first set-up llama-cpp-python is still compiling when the job starts: the rows that need no LLM run
# meanwhile, then the job waits for the build (saying how far it is) and runs the LLM rows into the same folder.
# Arguments go to `llmastar bench paper`; given any, the job runs as asked once the build is done.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh main
if bash scripts/llm_runtime.sh building; then
  if [ $# -eq 0 ]; then
    echo "main: the rows that need no LLM first, while llama-cpp-python builds"
    .venv/bin/llmastar bench paper --quick --out results/paper --only classical,oracle,ppo
  fi
  echo "main: the LLM rows wait for llama-cpp-python's build"
  bash scripts/llm_runtime.sh wait
  bash scripts/setup.sh main  # what needed llama-cpp-python installs now, in seconds
fi
.venv/bin/llmastar bench paper --quick --out results/paper "$@"
