#!/usr/bin/env bash
# Serve the documentation site locally (MkDocs with Material) at http://127.0.0.1:8001, rebuilt as files change.
# `bash scripts/docs.sh build` writes it to site/ instead, failing on any warning (what scripts/test.sh runs).
set -euo pipefail
cd "$(dirname "$0")/.."
export NO_MKDOCS_2_WARNING=1  # Material prints a notice about its successor on every build
bash scripts/setup.sh test
if [ "${1:-serve}" = build ]; then
  .venv/bin/mkdocs build --strict --quiet
else
  .venv/bin/mkdocs serve --dev-addr 127.0.0.1:8001
fi
