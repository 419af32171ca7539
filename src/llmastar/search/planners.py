"""The Planner protocol, and a classical planner as a ranking of open cells on the shared kernel (their
entries, names and options are in llmastar.catalog.classical)."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Protocol

from llmastar.search.best_first import Ranking, run_best_first
from llmastar.search.budget import Budget
from llmastar.search.problem import Problem
from llmastar.search.result import Result


class Planner(Protocol):
    @property
    def name(self) -> str: ...

    def plan(self, problem: Problem, budget: Budget = Budget(), trace: bool = False) -> Result: ...


@dataclass(frozen=True)
class BestFirstPlanner:
    """A classical planner: a name and a ranking of open cells on the shared kernel."""

    name: str
    ranking: Ranking

    def plan(self, problem: Problem, budget: Budget = Budget(), trace: bool = False) -> Result:
        return run_best_first(self.name, problem, self.ranking, budget, trace)
