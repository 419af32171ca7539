#!/usr/bin/env bash
# Set up what the tests need if not done yet (the main job's parts plus the test-only parts), check the code
# (ruff's lint and format check, mypy, the import layers), then run the tests.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh test
echo "checks: ruff, mypy, import layers"
.venv/bin/ruff check src tests benchmarks
.venv/bin/ruff format --check src
.venv/bin/mypy
.venv/bin/lint-imports --no-cache >/dev/null || .venv/bin/lint-imports --no-cache
.venv/bin/python -m pytest -q "$@"
