"""The paper's LLM A* as its authors ran it: at every expanded cell the advisor names the moves worth
taking, and only those neighbours enter the open list (ranked by f = g + h, a correct A*)."""

from __future__ import annotations

import time
from collections.abc import Sequence
from dataclasses import dataclass, field

from llmastar.errors import LlmBudgetSpent
from llmastar.grid.core import Cell
from llmastar.planners.advisor import Advisor, AdvisorFactory
from llmastar.planners.hooked_search import SearchRecord, hooked_astar
from llmastar.planners.outcome import advised_result
from llmastar.search.budget import Budget
from llmastar.search.problem import Problem
from llmastar.search.result import Result, Status


@dataclass
class PruningHook:
    """Asks the advisor per expansion. With no valid proposal it allows every valid move; the moves it
    prunes are held back and admitted if the open list runs dry, so the search stays complete. Both
    count as fallbacks."""

    problem: Problem
    advisor: Advisor
    fallbacks: int = 0
    held_back: list[tuple[Cell, Cell]] = field(default_factory=list)

    def __call__(self, cell: Cell, parent: Cell | None) -> Sequence[Cell]:
        valid = self.problem.motion.neighbours(self.problem.grid, cell)
        proposed = set(self.advisor.moves(cell, parent) or [])
        chosen = [n for n in valid if n in proposed]
        if not chosen:
            self.fallbacks += 1
            return valid
        self.held_back.extend((cell, n) for n in valid if n not in proposed)
        return chosen

    def reserve(self) -> list[tuple[Cell, Cell]]:
        released, self.held_back = self.held_back, []
        if released:
            self.fallbacks += 1
        return released


@dataclass(frozen=True)
class LlmStepAStar:
    advisor_factory: AdvisorFactory
    name: str = "llm-astar-step"

    def plan(self, problem: Problem, budget: Budget = Budget(), trace: bool = False) -> Result:
        started = time.perf_counter()
        invalid = problem.invalid_status()
        if invalid is not None:
            return Result(self.name, invalid)
        advisor = self.advisor_factory(problem)
        hook = PruningHook(problem, advisor)
        record = SearchRecord()
        try:
            record = hooked_astar(problem, problem.start, [problem.goal], hook, budget=budget, clock_start=started,
                                  record=record, reserve=hook.reserve)
        except LlmBudgetSpent:
            record.status = Status.BUDGET_LLM
        return advised_result(self.name, problem, advisor, record.status, record.path, record.cost,
                              record.expansion_order, record.open_cells, record.closed_cells, started,
                              hook.fallbacks, trace)
