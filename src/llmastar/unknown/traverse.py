"""A robot that senses as it moves: it plans on its belief, follows the plan one move at a time, senses,
and plans again when the rest of its plan runs into an obstacle it has just seen. The whole walk is one
Result: the cells travelled (the path, its length, MDT and cost), the replans, the search summed over all
plans, the LLM's calls and tokens, and a step-by-step trace for figures."""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from llmastar.advice.advisor import Progress, Walked
from llmastar.grid.core import Cell
from llmastar.planners.base import make_trace
from llmastar.search.budget import Budget
from llmastar.search.motion import MotionModel
from llmastar.search.problem import Problem
from llmastar.search.result import Result, SearchStats, Status
from llmastar.unknown.graph import FreeArray
from llmastar.unknown.replanners import Replan, Replanner
from llmastar.unknown.sensing import Belief, SensingModel
from llmastar.usage import Usage


@dataclass
class Effort:
    """Summed over every plan of a walk."""

    plans: int = 0
    expanded: int = 0
    searched: int = 0
    closed: set[Cell] = field(default_factory=set)
    touched: set[Cell] = field(default_factory=set)
    llm: Usage = Usage()
    fallbacks: int = 0
    subgoals: list[list[int]] = field(default_factory=list)

    def add(self, replan: Replan) -> None:
        self.plans += 1
        self.expanded += replan.expanded
        self.searched += replan.searched
        self.closed |= replan.closed
        self.touched |= replan.touched | replan.closed
        if replan.result is not None:
            s = replan.result.stats
            self.llm += s.llm
            self.fallbacks += s.fallbacks
            self.subgoals.extend(replan.result.extras.get("subgoals", []))


def plan_still_good(motion: MotionModel, free: np.ndarray, plan: list[Cell]) -> bool:
    """Every move of the rest of the plan is still valid on the belief (the corner rule included)."""
    grid = FreeArray(free)
    return all(motion.is_valid_move(grid, a, (b[0] - a[0], b[1] - a[1])) for a, b in zip(plan, plan[1:]))


@dataclass
class Traversal:
    """Walks `problem` (whose grid is the true map) with `replanner`, sensing with `sensing`."""

    replanner: Replanner
    sensing: SensingModel
    prior: np.ndarray | None = None
    prior_name: str = ""
    #: Told after each step (a person watching the walk); None when nobody watches.
    observe: Callable[[Progress], None] | None = None

    def run(self, problem: Problem, budget: Budget = Budget(), trace: bool = False) -> Result:
        started = time.perf_counter()
        truth, motion = problem.grid, problem.motion
        name = self.replanner.name
        if not truth.in_bounds(problem.start) or not truth.in_bounds(problem.goal):
            invalid = problem.invalid_status()
            return Result(name, invalid or Status.NO_PATH, stats=SearchStats(wall_s=time.perf_counter() - started))
        if not truth.is_free(problem.start):
            return Result(name, Status.START_BLOCKED, stats=SearchStats(wall_s=time.perf_counter() - started))
        belief = Belief(truth, self.prior) if self.prior is not None else Belief.free_space(truth)
        belief.free[problem.start] = True  # the robot stands there
        effort = Effort()
        planned_on = belief.free.copy()
        steps: list[dict] = []
        at, walk, replans = problem.start, [problem.start], 0
        belief.sense(self.sensing.visible(truth, at))

        distrusted = False  # set once the prior left no path: from then on its unsensed blocks are not believed

        def replan() -> Replan:
            nonlocal planned_on, distrusted
            while True:
                free = belief.free | ~belief.known if distrusted else belief.free.copy()
                changed = [(int(i), int(j)) for i, j in np.argwhere(free != planned_on)]
                planned_on = free
                made = self.replanner.plan(free, at, problem.goal, changed)
                effort.add(made)
                # A prior that blocks unsensed cells may be wrong: with no path, plan through them too.
                doubtful = self.prior is not None and (~belief.free & ~belief.known).any()
                if made.path is not None or distrusted or not doubtful:
                    return made
                distrusted = True

        made = replan()
        plan = made.path
        status = Status.FOUND
        limit = 4 * truth.free_count() + 4
        while at != problem.goal:
            if plan is None:
                status = made.status if made.status is not Status.FOUND else Status.NO_PATH
                break
            if len(walk) > limit:
                status = Status.STALLED
                break
            if budget.max_seconds is not None and time.perf_counter() - started >= budget.max_seconds:
                status = Status.BUDGET_SECONDS
                break
            if budget.max_expansions is not None and effort.expanded >= budget.max_expansions:
                status = Status.BUDGET_EXPANSIONS
                break
            at = plan[1]
            walk.append(at)
            plan = plan[1:]
            seen = belief.sense(self.sensing.visible(truth, at))
            replanned = False
            if at != problem.goal and not plan_still_good(motion, belief.free, plan):
                made = replan()
                plan, replans, replanned = made.path, replans + 1, True
            if self.observe is not None:
                self.observe(Walked(tuple(walk), replans))
            if trace:
                steps.append(
                    {
                        "at": list(at),
                        "seen": [list(c) for c in seen],
                        "replanned": replanned,
                        "plan": [list(c) for c in plan] if plan is not None else [],
                    }
                )
        found = status is Status.FOUND
        wall = time.perf_counter() - started
        # The plans searched the belief; figures and counts keep the cells that are free on the true map.
        closed = {c for c in effort.closed if truth.free[c]}
        opened = {c for c in effort.touched if truth.free[c]} - closed
        stats = SearchStats(
            expanded=effort.expanded,
            open_size=len(opened),
            closed_size=len(closed),
            search_s=max(wall - effort.llm.seconds, 0.0),
            wall_s=wall,
            llm=effort.llm,
            fallbacks=effort.fallbacks,
            accessed=None,
        )
        extras: dict[str, Any] = {
            "sensing": {"radius": self.sensing.radius, "model": self.sensing.kind},
            "prior": self.prior_name or None,
            "replans": replans,
            "plans": effort.plans,
            "search_effort": effort.searched,
            "expanded_summed": effort.expanded,
            "cells_known": int(belief.known.sum()),
            "travelled_cost": motion.path_cost(walk),
        }
        if effort.subgoals:
            extras["subgoals"] = effort.subgoals
        if made.result is not None:
            extras.update({k: made.result.extras[k] for k in ("advisor", "llm_error") if k in made.result.extras})
        search_trace = None
        if trace:
            extras["steps"] = steps
            search_trace = make_trace(truth, sorted(closed), opened)
        return Result(
            name, status, tuple(walk), motion.path_cost(walk) if found else math.inf, stats, search_trace, extras
        )
