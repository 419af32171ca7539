#!/usr/bin/env bash
# The embedded LLM's runtime, llama-cpp-python, which has no binary wheel here and builds from source for minutes.
# It builds in the background, so the rows that need no LLM run meanwhile.
#   llm_runtime.sh start      begin the build (returns at once) unless llama_cpp imports, a build is running, or pip
#                             kept a wheel from an earlier build (then it installs that, in seconds)
#   llm_runtime.sh building   exit 0 while a started build has not been waited for
#   llm_runtime.sh wait       wait for the build, a line each tenth of the way; on failure the log's tail, one
#                             sentence naming the whole log, and exit 1
# LLMASTAR_LLAMA_BUILD replaces the build command (the tests give one that fails, to see the failure end the job).
set -euo pipefail
cd "$(dirname "$0")/.."

say() { printf 'setup: %s\n' "$*"; }
elapsed() { local s=$(( $(date +%s) - $1 )); printf '%d min %02d s' $((s / 60)) $((s % 60)); }
pip() { .venv/bin/python -m pip --disable-pip-version-check "$@"; }
imports() { .venv/bin/python -c "import llama_cpp" 2>/dev/null; }

llama="llama-cpp-python>=0.3.2"
state=.venv/llama-build
log=.venv/llama-cpp-python-build.log

# A native build crashed on this machine's AVX-512/AMX CPU, so it is built for any x86-64 with AVX2, and only what
# llmastar loads (libllama and libggml*): no multimodal library, tests, examples or tools, and no `common` library
# (chat parsers, argument parsing, an HTTP client), which llama-cpp-python forces on and skip-common.cmake turns off.
export CMAKE_ARGS="${CMAKE_ARGS:--DGGML_NATIVE=OFF -DGGML_AVX2=ON -DGGML_AVX512=OFF -DGGML_AMX_INT8=OFF -DGGML_AMX_TILE=OFF -DLLAVA_BUILD=OFF -DLLAMA_BUILD_TESTS=OFF -DLLAMA_BUILD_EXAMPLES=OFF -DLLAMA_BUILD_TOOLS=OFF -DCMAKE_PROJECT_llama.cpp_INCLUDE=$PWD/scripts/skip-common.cmake}"
build="${LLMASTAR_LLAMA_BUILD:-.venv/bin/python -m pip --disable-pip-version-check install -v --no-deps '$llama'}"

running() { [ -f "$state/pid" ] && [ ! -f "$state/rc" ] && kill -0 "$(cat "$state/pid")" 2>/dev/null; }

start() {
  if imports || running; then return 0; fi
  if [ -n "$(pip cache list 'llama_cpp_python*' --format abspath 2>/dev/null)" ]; then
    say "installing llama-cpp-python from the wheel pip built on an earlier run"
    pip install -qq --no-deps "$llama"
    return 0
  fi
  rm -rf "$state"
  mkdir -p "$state"
  date +%s > "$state/began"
  say "building llama-cpp-python from source in the background, once: a few minutes on 2 cores (log: $log)"
  # setsid: the build outlives this script, and a Ctrl-C in the terminal that started it does not reach it.
  setsid bash -c 'bash -c "$1" > "$2" 2>&1; echo $? > "$3"' build "$build" "$log" "$state/rc" < /dev/null > /dev/null 2>&1 &
  echo $! > "$state/pid"
}

# The compiler's progress in the log, as a whole percentage: "[ 40%]" from make, "[40/100]" from ninja.
progress() {
  awk 'match($0, /^ *\[ *[0-9]+%\]/) { p = substr($0, RSTART, RLENGTH); gsub(/[^0-9]/, "", p); pct = p + 0 }
       match($0, /^ *\[[0-9]+\/[0-9]+\]/) { split(substr($0, RSTART, RLENGTH), a, /[^0-9]+/); pct = int(100 * a[2] / a[3]) }
       END { print pct + 0 }' "$log" 2>/dev/null || echo 0
}

wait_for_build() {
  if [ ! -d "$state" ]; then
    imports && return 0
    say "llama-cpp-python is not installed and no build was started; run: bash scripts/setup.sh main" >&2
    return 1
  fi
  local began shown=-1 pct
  began="$(cat "$state/began")"
  while [ ! -f "$state/rc" ]; do
    if ! kill -0 "$(cat "$state/pid")" 2>/dev/null && [ ! -f "$state/rc" ]; then
      sleep 1
      [ -f "$state/rc" ] || echo 137 > "$state/rc"
      break
    fi
    pct="$(progress)"
    if [ "$pct" -ge $((shown + 10)) ]; then
      shown=$((pct - pct % 10))
      say "  compiling llama.cpp: $shown% ($(elapsed "$began"))"
    fi
    sleep 2
  done
  local rc
  rc="$(cat "$state/rc")"
  if [ "$rc" != 0 ]; then
    tail -n 30 "$log" >&2
    say "the llama-cpp-python build failed (exit $rc); the whole log is in $log" >&2
    return 1
  fi
  say "built llama-cpp-python in $(elapsed "$began")"
  rm -rf "$state"
}

case "${1:-}" in
  start) start ;;
  building) running || { [ -d "$state" ] && [ -f "$state/rc" ]; } ;;
  wait) wait_for_build ;;
  *) echo "llm_runtime: use 'start', 'building' or 'wait'." >&2; exit 2 ;;
esac
