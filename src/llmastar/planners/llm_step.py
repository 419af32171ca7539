"""The paper's LLM A* as its authors ran it: at every expanded cell the advisor names the moves worth
taking, and only those neighbours enter the open list (ranked by f = g + h, a correct A*)."""

from __future__ import annotations

import time
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Protocol

from llmastar.errors import LlmBudgetSpent
from llmastar.grid.core import Cell
from llmastar.planners.advisor import Advisor, AdvisorFactory
from llmastar.planners.hooked_search import SearchRecord, hooked_astar
from llmastar.planners.outcome import advised_result
from llmastar.planners.review import StopPlanning, Verdict
from llmastar.search.budget import Budget
from llmastar.search.problem import Problem
from llmastar.search.result import Result, Status


class MoveReviewer(Protocol):
    """A person watching each expansion's proposed moves (runs in the planner's thread)."""

    def review_moves(self, cell: Cell, proposed: list[Cell], valid: list[Cell]) -> Verdict: ...

    def guidance(self) -> list[str]: ...


@dataclass
class PruningHook:
    """Asks the advisor per expansion. With no valid proposal it allows every valid move; the moves it
    prunes are held back and admitted if the open list runs dry, so the search stays complete. Both
    count as fallbacks."""

    problem: Problem
    advisor: Advisor
    fallbacks: int = 0
    held_back: list[tuple[Cell, Cell]] = field(default_factory=list)
    reviewer: MoveReviewer | None = None

    def __call__(self, cell: Cell, parent: Cell | None) -> Sequence[Cell]:
        valid = self.problem.motion.neighbours(self.problem.grid, cell)
        if self.reviewer is not None:
            self.reviewer.guidance()  # take in what the person typed since the last proposal
        proposed = set(self.advisor.moves(cell, parent) or [])
        chosen = [n for n in valid if n in proposed]
        if not chosen:
            self.fallbacks += 1
            chosen = valid
        if self.reviewer is not None:
            chosen = self._reviewed(cell, chosen, valid)
        self.held_back.extend((cell, n) for n in valid if n not in chosen)
        return chosen

    def _reviewed(self, cell: Cell, chosen: list[Cell], valid: list[Cell]) -> list[Cell]:
        """The person's verdict: accept the moves, decline them (every valid move), edit them, or stop."""
        assert self.reviewer is not None
        verdict = self.reviewer.review_moves(cell, chosen, valid)
        if verdict.action == "stop":
            raise StopPlanning()
        if verdict.action == "decline":
            return valid
        if verdict.action == "edit":
            edited = [n for n in valid if n in verdict.cells]
            return edited or chosen
        return chosen

    def reserve(self) -> list[tuple[Cell, Cell]]:
        released, self.held_back = self.held_back, []
        if released:
            self.fallbacks += 1
        return released


@dataclass(frozen=True)
class LlmStepAStar:
    advisor_factory: AdvisorFactory
    reviewer: MoveReviewer | None = None
    name: str = "llm-astar-step"

    def plan(self, problem: Problem, budget: Budget = Budget(), trace: bool = False) -> Result:
        started = time.perf_counter()
        invalid = problem.invalid_status()
        if invalid is not None:
            return Result(self.name, invalid)
        advisor = self.advisor_factory(problem)
        hook = PruningHook(problem, advisor, reviewer=self.reviewer)
        record = SearchRecord()
        try:
            record = hooked_astar(problem, problem.start, [problem.goal], hook, budget=budget, clock_start=started,
                                  record=record, reserve=hook.reserve)
        except LlmBudgetSpent:
            record.status = Status.BUDGET_LLM
        except StopPlanning:
            record.status = Status.STOPPED
        return advised_result(self.name, problem, advisor, record.status, record.path, record.cost,
                              record.expansion_order, record.open_cells, record.closed_cells, started,
                              hook.fallbacks, trace)
