"""Shared fixtures: where the read-only shared data lives (beside the checkout), and small helpers."""

from __future__ import annotations

import os
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
#: The project's shared data beside the checkout when it is there; else the copy of the paper maps and
#: MovingAI samples kept in tests/data/shared, so a clone anywhere runs the whole suite.
SHARED = Path(os.environ.get("LLMASTAR_SHARED") or (ROOT.parent / "shared" if (ROOT.parent / "shared").is_dir()
                                                    else ROOT / "tests" / "data" / "shared"))
PAPER_MAPS_DIR = SHARED / "paper-maps"
MOVINGAI_DIR = SHARED / "benchmarks" / "movingai"


@pytest.fixture
def paper_maps_dir() -> Path:
    if not PAPER_MAPS_DIR.is_dir():
        pytest.skip(f"{PAPER_MAPS_DIR} is absent")
    return PAPER_MAPS_DIR


@pytest.fixture
def movingai_dir() -> Path:
    if not MOVINGAI_DIR.is_dir():
        pytest.skip(f"{MOVINGAI_DIR} is absent")
    return MOVINGAI_DIR


@pytest.fixture(scope="session")
def embedded_client():
    """The embedded model (SmolLM2-135M, in-process), loaded once for every test that asks it."""
    from llmastar.llm.spec import LlmSettings, build_client

    return build_client(LlmSettings())


#: Fixtures that start something heavy: the embedded model, llama.cpp's server, `llmastar serve`, Chromium.
SLOW_FIXTURES = frozenset({"embedded_client", "llama_server", "llama_server_without_logprobs", "server", "served",
                           "browser"})


def pytest_collection_modifyitems(items: list[pytest.Item]) -> None:
    """A test that uses a heavy fixture is slow, whether or not it says so."""
    for item in items:
        if SLOW_FIXTURES & set(getattr(item, "fixturenames", ())):
            item.add_marker(pytest.mark.slow)


@pytest.fixture(autouse=True)
def _heavy_parts_only_in_slow_tests(request: pytest.FixtureRequest, monkeypatch: pytest.MonkeyPatch) -> None:
    """The `slow` marker is exactly on the tests that load the embedded model, train PPO, or start a server,
    Ray or a browser: a test without it that tries fails at once, naming what it tried."""
    if request.node.get_closest_marker("slow") is not None:
        return

    def refused(what: str):
        def fail(*_: object, **__: object) -> None:
            pytest.fail(f"this test {what}; mark it @pytest.mark.slow")

        return fail

    import llmastar.llm.embedded
    import llmastar.rl.planner
    import llmastar.rl.train

    monkeypatch.setattr(llmastar.llm.embedded, "load_gguf", refused("loads the embedded model"))
    monkeypatch.setattr(llmastar.rl.train, "train_ppo", refused("trains PPO"))
    monkeypatch.setattr(llmastar.rl.planner, "train_ppo", refused("trains PPO"))
    try:
        import ray
    except ImportError:
        return
    monkeypatch.setattr(ray, "init", refused("starts Ray"))
