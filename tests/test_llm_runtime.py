"""scripts/llm_runtime.sh, the background build of llama-cpp-python that the main job's LLM rows wait for.

The real build takes minutes and, once pip has cached its wheel, never runs again on this machine, so a build
that fails cannot be shown with the real one: these tests give the script a build command of their own (its
LLMASTAR_LLAMA_BUILD), in a checkout of their own whose .venv is a real virtual environment without llama_cpp.
Every call has a timeout, so a wait that never ends fails the test instead of hanging the suite."""

from __future__ import annotations

import os
import shutil
import subprocess
import venv
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="module")
def checkout(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A folder laid out like a checkout: scripts/ and a .venv whose python cannot import llama_cpp."""
    folder = tmp_path_factory.mktemp("checkout")
    shutil.copytree(ROOT / "scripts", folder / "scripts")
    venv.create(folder / ".venv", with_pip=False, system_site_packages=False)
    return folder


def runtime(checkout: Path, command: str, build: str, timeout: float = 60) -> subprocess.CompletedProcess[str]:
    # PIP_NO_INDEX: the cache check must not reach an index; there is no pip in this .venv anyway.
    environment = {**os.environ, "LLMASTAR_LLAMA_BUILD": build, "PIP_NO_INDEX": "1"}
    return subprocess.run(
        ["bash", str(checkout / "scripts" / "llm_runtime.sh"), command],
        capture_output=True,
        text=True,
        env=environment,
        timeout=timeout,
    )


def test_a_failing_build_ends_the_wait_with_one_sentence_and_a_nonzero_exit(checkout: Path) -> None:
    build = "echo '[ 40%] compiling ggml'; sleep 1; echo 'cc1plus: fatal error: out of memory'; exit 3"
    started = runtime(checkout, "start", build)
    assert started.returncode == 0, started.stderr
    assert "in the background" in started.stdout
    assert runtime(checkout, "building", build).returncode == 0
    waited = runtime(checkout, "wait", build)
    assert waited.returncode == 1
    assert "cc1plus: fatal error: out of memory" in waited.stderr  # the log's tail, so the cause is on screen
    assert "the llama-cpp-python build failed (exit 3); the whole log is in .venv/llama-cpp-python-build.log" in (
        waited.stderr
    )
    assert "compiling llama.cpp: 40%" in waited.stdout
    assert "Traceback" not in waited.stderr
    assert "fatal error" in (checkout / ".venv" / "llama-cpp-python-build.log").read_text()
    # Asked again (main.sh run a second time), the failure is said again rather than waited on for ever.
    assert runtime(checkout, "wait", build).returncode == 1


def test_a_build_that_dies_without_an_exit_status_is_a_failure_too(checkout: Path) -> None:
    build = "kill -9 $$"
    assert runtime(checkout, "start", build).returncode == 0
    waited = runtime(checkout, "wait", build)
    assert waited.returncode == 1
    assert "the llama-cpp-python build failed" in waited.stderr


def test_waiting_without_a_build_says_how_to_start_one(tmp_path: Path) -> None:
    shutil.copytree(ROOT / "scripts", tmp_path / "scripts")
    venv.create(tmp_path / ".venv", with_pip=False)
    waited = runtime(tmp_path, "wait", "true")
    assert waited.returncode == 1
    assert "no build was started; run: bash scripts/setup.sh main" in waited.stderr
    assert runtime(tmp_path, "building", "true").returncode == 1

