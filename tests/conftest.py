"""Shared fixtures: where the read-only shared data lives (beside the checkout), and small helpers."""

from __future__ import annotations

import os
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
SHARED = Path(os.environ.get("LLMASTAR_SHARED", ROOT.parent / "shared"))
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
