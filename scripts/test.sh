#!/usr/bin/env bash
# Set up what the tests need if not done yet (the main job's parts plus the test-only parts), check the code
# (ruff's lint and format check, mypy, the import layers, `mkdocs build --strict`), then run the tests on every core (pytest-xdist; tests
# that share a server, a browser or a loaded model run on one worker) and print the 15 slowest, so growth shows.
# Arguments go to pytest: `bash scripts/test.sh -m "not slow"` is the quick loop, `-n 0` runs in one process.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh test
echo "checks: ruff, mypy, import layers, the docs site"
.venv/bin/ruff check src tests benchmarks
.venv/bin/ruff format --check src
.venv/bin/mypy
.venv/bin/lint-imports --no-cache >/dev/null || .venv/bin/lint-imports --no-cache
NO_MKDOCS_2_WARNING=1 .venv/bin/mkdocs build --strict --quiet --site-dir "$(mktemp -d)"  # a broken link, page or API name fails here
.venv/bin/python -m pytest -q -n auto --dist loadgroup --durations=15 "$@"
