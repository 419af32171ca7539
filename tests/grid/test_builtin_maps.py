import json

import numpy as np
import pytest

from llmastar.grid.builtin import PAPER_MAPS
from llmastar.grid.text import load_text

FILE_NAMES = {"aisle": "Aisle", "canyon": "Canyon", "double-door": "Double_door"}


def _file_name(name: str) -> str:
    kind, size = name.rsplit("-", 1)
    return f"{FILE_NAMES[kind]}_{size}"


@pytest.mark.parametrize("name", list(PAPER_MAPS))
def test_builtin_map_matches_the_authors_grid_cell_for_cell(name, paper_maps_dir):
    expected = load_text(paper_maps_dir / f"{_file_name(name)}.txt")
    ours = PAPER_MAPS[name].grid()
    assert ours.shape == expected.shape
    mismatched = np.argwhere(ours.free != expected.free)
    assert mismatched.size == 0, f"cells differ at {mismatched[:5].tolist()}"


@pytest.mark.parametrize("name", list(PAPER_MAPS))
def test_builtin_start_and_goal_are_the_papers(name, paper_maps_dir):
    meta = json.loads((paper_maps_dir / "reference" / "maps_meta.json").read_text())[_file_name(name)]
    paper_map = PAPER_MAPS[name]
    assert list(paper_map.start) == meta["start"]
    assert list(paper_map.goal) == meta["goal"]
    grid = paper_map.grid()
    assert grid.is_free(paper_map.start) and grid.is_free(paper_map.goal)


def test_nine_maps_with_the_documented_names():
    assert sorted(PAPER_MAPS) == sorted(f"{k}-{s}" for k in FILE_NAMES for s in (16, 24, 32))
