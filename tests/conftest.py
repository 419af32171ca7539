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
