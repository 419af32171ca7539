"""A planner as a robot in terrain it has not seen: the Planner that `--sensing R` builds. The registry
hands it a replanner factory (repeated A*, D* Lite, or any planner built anew on the belief each time);
this module knows no planner by name."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from llmastar.advice.advisor import Progress
from llmastar.search.budget import Budget
from llmastar.search.problem import Problem
from llmastar.search.result import Result
from llmastar.unknown.prior import load_prior
from llmastar.unknown.replanners import DStarLite, Replanner
from llmastar.unknown.sensing import SensingModel
from llmastar.unknown.traverse import Traversal


@dataclass(frozen=True)
class DStarLitePlanner:
    """D* Lite on a map it knows whole: one search (backward, from the goal), no repairs to make."""

    name: str = "dstar-lite"

    def plan(self, problem: Problem, budget: Budget = Budget(), trace: bool = False) -> Result:
        whole = SensingModel(max(problem.grid.shape))
        return Traversal(DStarLite(problem.motion, costs=problem.multipliers), whole).run(problem, budget, trace)


@dataclass(frozen=True)
class SensingPlanner:
    name: str
    #: The replanner for a query on the true map (made per plan: it keeps the walk's state).
    replanner: Callable[[Problem], Replanner]
    sensing: SensingModel
    #: What the robot believed before it started: free cells, a map file, 'stale:SEED', or None.
    prior: np.ndarray | str | None = None
    #: Told after each step of the walk (a person watching it).
    observe: Callable[[Progress], None] | None = None

    def plan(self, problem: Problem, budget: Budget = Budget(), trace: bool = False) -> Result:
        prior, prior_name = load_prior(self.prior, problem.grid)
        traversal = Traversal(self.replanner(problem), self.sensing, prior, prior_name, self.observe)
        return traversal.run(problem, budget, trace)
