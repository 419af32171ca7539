#!/usr/bin/env bash
# Set up what the tests need if not done yet (the main job's parts plus the test-only ones), then run them.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh test
.venv/bin/python -m pytest -q "$@"
