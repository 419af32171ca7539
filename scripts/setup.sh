#!/usr/bin/env bash
# Create .venv in the checkout and install llmastar; quick when already done.
#   setup.sh        what the main job needs (llmastar, the embedded LLM, PPO)
#   setup.sh test   that plus the test-only parts (pytest, llama.cpp's server, Playwright, Ray, Chromium)
# Each step says what it does in one line, so the long llama-cpp-python build never looks like a hang.
set -euo pipefail
cd "$(dirname "$0")/.."
PYTHON="${PYTHON:-python3}"
purpose="${1:-main}"
case "$purpose" in
  main) extras="rl" ;;
  test) extras="test" ;;
  *) echo "setup: unknown purpose '$purpose'; use 'main' or 'test'." >&2; exit 2 ;;
esac

say() { printf 'setup: %s\n' "$*"; }
elapsed() { local s=$(( $(date +%s) - $1 )); printf '%d min %02d s' $((s / 60)) $((s % 60)); }
# -qq below: quiet and without warnings (pip here warns about every configured package index); errors still show.
pip() { .venv/bin/python -m pip --disable-pip-version-check "$@"; }

# System packages a bare Debian lacks: a C/C++ compiler (llama-cpp-python builds from source) and, for the
# tests only, the Chromium the browser test drives. Installed with apt when missing and we may.
missing=()
command -v g++ >/dev/null 2>&1 || missing+=(build-essential)
if [ "$purpose" = test ]; then
  command -v chromium >/dev/null 2>&1 || missing+=(chromium)
fi
if [ ${#missing[@]} -gt 0 ]; then
  if command -v apt-get >/dev/null 2>&1 && [ "$(id -u)" = 0 ]; then
    say "installing ${missing[*]} with apt (about a minute)"
    export DEBIAN_FRONTEND=noninteractive
    apt-get update -q >/dev/null
    apt-get install -y -q "${missing[@]}" >/dev/null
  else
    say "missing ${missing[*]}; install them with your package manager (not root, or no apt here)"
  fi
fi

if [ ! -x .venv/bin/python ]; then
  say "creating .venv with $("$PYTHON" --version)"
  "$PYTHON" -m venv .venv
fi

stamp=".venv/.llmastar-$purpose"
want="$(sha256sum pyproject.toml scripts/setup.sh | sha256sum | cut -d' ' -f1)"
if [ -f "$stamp" ] && [ "$(cat "$stamp")" = "$want" ]; then
  say "already set up for the $purpose job (.venv is current)"
  exit 0
fi

# torch 2.13.0 is the CPU build this machine serves from disk; any other version downloads gigabytes.
if ! .venv/bin/python -c "import torch" 2>/dev/null; then
  say "installing PyTorch 2.13.0, the CPU build (for the PPO baseline)"
  pip install -qq "torch==2.13.0"
fi

# llama-cpp-python has no binary wheel here and builds from source. A native build crashed on this
# machine's AVX-512/AMX CPU, so it is built for any x86-64 with AVX2, and only what llmastar loads: no
# multimodal library (LLAVA_BUILD), no tests, examples or tools. pip caches the wheel, so this is paid once.
export CMAKE_ARGS="${CMAKE_ARGS:--DGGML_NATIVE=OFF -DGGML_AVX2=ON -DGGML_AVX512=OFF -DGGML_AMX_INT8=OFF -DGGML_AMX_TILE=OFF -DLLAVA_BUILD=OFF -DLLAMA_BUILD_TESTS=OFF -DLLAMA_BUILD_EXAMPLES=OFF -DLLAMA_BUILD_TOOLS=OFF}"
llama="llama-cpp-python>=0.3.2"
if ! .venv/bin/python -c "import llama_cpp" 2>/dev/null; then
  if [ -n "$(pip cache list 'llama_cpp_python*' --format abspath 2>/dev/null)" ]; then
    say "installing llama-cpp-python from the wheel pip built on an earlier run"
    pip install -qq "$llama"
  else
    say "building llama-cpp-python from source, once: about 5 minutes on 2 cores (pip keeps the wheel)"
    log=.venv/llama-cpp-python-build.log
    began=$(date +%s)
    # pip -v shows the compiler's progress ("[ 40%]" or "[40/100]"); print a line each tenth of the way.
    if ! pip install -v "$llama" 2>&1 | tee "$log" | awk -v began="$began" '
        match($0, /^ *\[ *[0-9]+%\]/) { p = substr($0, RSTART, RLENGTH); gsub(/[^0-9]/, "", p); pct = p + 0 }
        match($0, /^ *\[[0-9]+\/[0-9]+\]/) { split(substr($0, RSTART, RLENGTH), a, /[^0-9]+/); pct = int(100 * a[2] / a[3]) }
        pct >= shown + 10 { shown = pct - pct % 10; s = systime() - began
                            printf "setup:   compiling llama.cpp: %d%% (%d min %02d s)\n", shown, s / 60, s % 60; fflush() }'
    then
      tail -n 30 "$log" >&2
      say "the llama-cpp-python build failed; the whole log is in $log" >&2
      exit 1
    fi
    say "built llama-cpp-python in $(elapsed "$began")"
  fi
fi

if [ "$purpose" = test ]; then
  say "installing llmastar with the test tools (pytest, llama.cpp's server, Playwright, Ray)"
else
  say "installing llmastar and what the main job needs (numpy, numba, stable-baselines3, ...)"
fi
began=$(date +%s)
pip install -qq -e ".[$extras]"
say "installed in $(elapsed "$began")"
echo "$want" > "$stamp"
