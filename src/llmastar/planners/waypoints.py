"""Meng et al.'s LLM-A* (EMNLP 2024 Findings), their method, not the seed paper's: one call returns
waypoints, and A* runs with its target switching from waypoint to waypoint. Unusable waypoints (off
the map, on an obstacle, repeated) are dropped, so at worst it is plain A* to the goal."""

from __future__ import annotations

import time
from dataclasses import dataclass

from llmastar.errors import LlmBudgetSpent
from llmastar.grid.core import Cell
from llmastar.planners.advisor import AdvisorFactory
from llmastar.planners.hooked_search import SearchRecord, all_valid, hooked_astar
from llmastar.planners.outcome import advised_result
from llmastar.search.budget import Budget
from llmastar.search.problem import Problem
from llmastar.search.result import Result, Status


@dataclass(frozen=True)
class LlmWaypoints:
    advisor_factory: AdvisorFactory
    name: str = "llm-waypoints"

    def plan(self, problem: Problem, budget: Budget = Budget(), trace: bool = False) -> Result:
        started = time.perf_counter()
        invalid = problem.invalid_status()
        if invalid is not None:
            return Result(self.name, invalid)
        advisor = self.advisor_factory(problem)
        record = SearchRecord()
        waypoints: list[Cell] = []
        fallbacks = 0
        try:
            proposed = list(advisor.waypoints() or [])
            for cell in proposed:
                if problem.grid.is_free(cell) and cell not in waypoints and cell not in (problem.start, problem.goal):
                    waypoints.append(cell)
            fallbacks = int(not waypoints)
            record = hooked_astar(problem, problem.start, [*waypoints, problem.goal], all_valid(problem),
                                  budget=budget, clock_start=started, record=record)
        except LlmBudgetSpent:
            record.status = Status.BUDGET_LLM
        return advised_result(self.name, problem, advisor, record.status, record.path, record.cost,
                              record.expansion_order, record.open_cells, record.closed_cells, started, fallbacks,
                              trace, extras={"waypoints": [list(c) for c in waypoints],
                                             "method": "Meng et al., EMNLP 2024 Findings"})
