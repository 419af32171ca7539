#!/usr/bin/env bash
# Create .venv in the checkout and install llmastar with what its tests need; quick when already done.
set -euo pipefail
cd "$(dirname "$0")/.."
PYTHON="${PYTHON:-python3}"
# System packages a bare Debian lacks: a C/C++ compiler (llama-cpp-python builds from source) and the
# Chromium the browser test drives. Installed with apt when missing and we may.
missing=()
command -v g++ >/dev/null 2>&1 || missing+=(build-essential)
command -v chromium >/dev/null 2>&1 || missing+=(chromium)
if [ ${#missing[@]} -gt 0 ] && command -v apt-get >/dev/null 2>&1 && [ "$(id -u)" = 0 ]; then
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -q >/dev/null
  apt-get install -y -q "${missing[@]}" >/dev/null
fi
if [ ! -x .venv/bin/python ]; then
  "$PYTHON" -m venv .venv
fi
stamp=.venv/.llmastar-installed
want="$(cat pyproject.toml | sha256sum | cut -d' ' -f1)"
# llama-cpp-python builds from source here; a native build crashed on this CPU (AVX-512/AMX), these
# flags build one that works on any x86-64 with AVX2. pip caches the wheel, so this is paid once.
export CMAKE_ARGS="${CMAKE_ARGS:--DGGML_NATIVE=OFF -DGGML_AVX2=ON -DGGML_AVX512=OFF -DGGML_AMX_INT8=OFF -DGGML_AMX_TILE=OFF}"
if [ ! -f "$stamp" ] || [ "$(cat "$stamp")" != "$want" ]; then
  # torch 2.13.0 is the CPU build this machine serves from disk; any other version downloads gigabytes.
  .venv/bin/python -m pip install --quiet --disable-pip-version-check "torch==2.13.0"
  .venv/bin/python -m pip install --quiet --disable-pip-version-check -e ".[test]"
  echo "$want" > "$stamp"
fi
