"""The authors' ranking reproduces their A* row: open and closed counts on all nine maps."""

import json

import pytest

from llmastar import metrics
from llmastar.grid.builtin import PAPER_MAPS
from llmastar.search import MotionModel, Problem
from llmastar import get_planner

REFERENCE_NAMES = {"aisle": "Aisle", "canyon": "Canyon", "double-door": "Double_door"}


@pytest.mark.parametrize("name", list(PAPER_MAPS))
def test_seed_ranking_reproduces_the_authors_search(name, paper_maps_dir):
    kind, size = name.rsplit("-", 1)
    reference = json.loads((paper_maps_dir / "reference" / "replay_seed_kernel_all8.json").read_text())
    expected = reference[f"{REFERENCE_NAMES[kind]}_{size}"]["seed_kernel_all8"]
    paper_map = PAPER_MAPS[name]
    result = get_planner("astar", ranking="seed").plan(
        Problem(paper_map.grid(), paper_map.start, paper_map.goal, MotionModel(corner_cutting=True)))
    assert result.found
    assert (result.stats.closed_size, result.stats.open_size) == (expected["closed"], expected["open"])
    assert metrics.search_complexity(result) == expected["search_complexity"]


def test_table_one_astar_row_search_complexity():
    row = []
    for name in ("aisle-24", "canyon-24", "double-door-24"):
        paper_map = PAPER_MAPS[name]
        result = get_planner("astar", ranking="seed").plan(
            Problem(paper_map.grid(), paper_map.start, paper_map.goal, MotionModel(corner_cutting=True)))
        row.append((metrics.search_complexity(result), metrics.path_length(result.path)))
    assert row == [(372, 27), (145, 24), (210, 31)]


def test_textbook_astar_searches_far_less_than_the_authors_ranking():
    for name in ("aisle-24", "canyon-24", "double-door-24"):
        paper_map = PAPER_MAPS[name]
        problem = Problem(paper_map.grid(), paper_map.start, paper_map.goal, MotionModel(corner_cutting=True))
        seed = get_planner("astar", ranking="seed").plan(problem)
        textbook = get_planner("astar").plan(problem)
        assert metrics.search_complexity(textbook) < metrics.search_complexity(seed)
        assert textbook.cost <= seed.cost + 1e-9
