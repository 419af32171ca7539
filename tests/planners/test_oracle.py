"""The oracle bound: with answers from the true optimal path, the LLM planners search fewer cells than
textbook A* at optimal cost. The numbers are what this code measured; a change to them is a change in
behaviour that BENCHMARKS.md must report."""

from __future__ import annotations

import pytest

from llmastar import metrics
from llmastar.grid.builtin import PAPER_MAPS
from llmastar.planners.hierarchical import HierarchicalLlmAStar
from llmastar.planners.llm_step import LlmStepAStar
from llmastar.planners.oracle import ORACLE_LABEL, OracleAdvisor
from llmastar.search.planners import get_planner
from llmastar.search.problem import Problem

#: map: (textbook A*, llm-astar-step, llm-astar without the value, llm-astar with it)
MEASURED = {
    "aisle-16": (84, 44, 68, 70), "canyon-16": (44, 19, 41, 43), "double-door-16": (85, 48, 65, 75),
    "aisle-24": (181, 89, 106, 119), "canyon-24": (78, 37, 72, 81), "double-door-24": (157, 95, 103, 112),
    "aisle-32": (314, 167, 149, 159), "canyon-32": (109, 82, 106, 101), "double-door-32": (259, 140, 146, 155),
}


@pytest.mark.parametrize("name", list(PAPER_MAPS))
def test_oracle_advised_planners_search_fewer_cells_than_textbook_astar_at_optimal_cost(name):
    problem = Problem(PAPER_MAPS[name].grid(), PAPER_MAPS[name].start, PAPER_MAPS[name].goal)
    astar = get_planner("astar").plan(problem)
    runs = [astar, LlmStepAStar(OracleAdvisor).plan(problem),
            HierarchicalLlmAStar(OracleAdvisor, adaptive_value=False).plan(problem),
            HierarchicalLlmAStar(OracleAdvisor).plan(problem)]
    assert tuple(metrics.search_complexity(r) for r in runs) == MEASURED[name]
    for result in runs[1:]:
        assert result.cost == pytest.approx(astar.cost)
        assert result.extras["advisor"] == ORACLE_LABEL and result.stats.llm_calls == 0
    assert metrics.search_complexity(runs[1]) < metrics.search_complexity(astar)
    assert metrics.search_complexity(runs[2]) < metrics.search_complexity(astar)
