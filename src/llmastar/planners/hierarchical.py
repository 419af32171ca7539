"""The paper's hierarchical LLM A* (Section III): the advisor picks sub-goals from the exploration
history, A* reaches each one, jump points are remembered for the next stage, and an optional learned
environment value shapes each stage's search. The last allowed stage always targets the goal, so the
planner is complete whatever the advisor says."""

from __future__ import annotations

import time
from typing import Protocol
from dataclasses import dataclass, field

import numpy as np

from llmastar.errors import LlmBudgetSpent
from llmastar.grid.core import Cell
from llmastar.planners.advisor import Advisor, AdvisorFactory, StageContext
from llmastar.planners.env_value import ValueSettings, environment_cost
from llmastar.planners.hooked_search import SearchRecord, all_valid, hooked_astar
from llmastar.planners.outcome import advised_result
from llmastar.planners.review import StopPlanning, Verdict
from llmastar.search.budget import Budget
from llmastar.search.problem import Problem
from llmastar.search.result import Result, Status

DEFAULT_MAX_STAGES = 8
#: Proposals a reviewer may decline in one stage before the goal itself is taken.
MAX_DECLINES = 5


class StageReviewer(Protocol):
    """A person (through the session engine) watching the stages; every method runs in the planner's thread."""

    def review(self, proposal: Cell, context: StageContext) -> Verdict: ...

    def guidance(self) -> list[str]: ...

    def stage_done(self, run: Exploration) -> None: ...


@dataclass
class Exploration:
    """Everything the stages have done so far."""

    path: list[Cell]
    open_cells: set[Cell] = field(default_factory=set)
    closed_cells: set[Cell] = field(default_factory=set)
    expansion_order: list[Cell] = field(default_factory=list)
    subgoals: list[Cell] = field(default_factory=list)
    jump_points: list[Cell] = field(default_factory=list)
    stages: list[dict] = field(default_factory=list)
    fallbacks: int = 0
    cost: float = 0.0

    def summary(self) -> str:
        searched = self.closed_cells | self.open_cells
        if not searched:
            return "nothing yet"
        rows = [c[0] for c in searched]
        cols = [c[1] for c in searched]
        return (f"{len(searched)} cells searched within rows {min(rows)}-{max(rows)} and columns "
                f"{min(cols)}-{max(cols)}; the path so far has {len(self.path)} cells")


@dataclass(frozen=True)
class HierarchicalLlmAStar:
    advisor_factory: AdvisorFactory
    max_stages: int = DEFAULT_MAX_STAGES
    adaptive_value: bool = True
    value_settings: ValueSettings = ValueSettings()
    seed: int = 0
    reviewer: StageReviewer | None = None
    name: str = "llm-astar"

    def plan(self, problem: Problem, budget: Budget = Budget(), trace: bool = False) -> Result:
        started = time.perf_counter()
        invalid = problem.invalid_status()
        if invalid is not None:
            return Result(self.name, invalid)
        advisor = self.advisor_factory(problem)
        run = Exploration(path=[problem.start])
        status = Status.NO_PATH
        try:
            status = self._stages(problem, advisor, run, budget, started)
        except LlmBudgetSpent:
            status = Status.BUDGET_LLM
        except StopPlanning:
            status = Status.STOPPED
        extras = {"stages": len(run.stages), "subgoals": [list(c) for c in run.subgoals],
                  "jump_points": [list(c) for c in run.jump_points], "stage_log": run.stages,
                  "adaptive_value": self.adaptive_value}
        return advised_result(self.name, problem, advisor, status, run.path, run.cost, run.expansion_order,
                              run.open_cells, run.closed_cells, started, run.fallbacks, trace, extras=extras)

    def _pick(self, problem: Problem, advisor: Advisor, run: Exploration, current: Cell, last: bool) -> Cell:
        """The next sub-goal: the advisor's if usable (else the goal, a counted fallback), then the
        reviewer's verdict on it: accepted, moved, declined (the advisor is asked again, told why) or stop."""
        if last:
            return problem.goal
        context = StageContext(current=current, goal=problem.goal, subgoals=list(run.subgoals),
                               explored=run.summary(), key_points=list(run.jump_points))
        for attempt in range(MAX_DECLINES + 1):
            if self.reviewer is not None:
                context.guidance = self.reviewer.guidance()
            proposal = advisor.subgoal(context) if attempt < MAX_DECLINES else problem.goal
            usable = (proposal is not None and problem.grid.is_free(proposal) and proposal != current
                      and proposal not in run.subgoals)
            if not usable:
                run.fallbacks += 1
                proposal = problem.goal
            assert proposal is not None
            if self.reviewer is None:
                return proposal
            verdict = self.reviewer.review(proposal, context)
            if verdict.action == "stop":
                raise StopPlanning()
            if verdict.action == "edit" and verdict.cell is not None:
                return verdict.cell
            if verdict.action == "accept" or attempt == MAX_DECLINES:
                return proposal
            reason = f": {verdict.reason}" if verdict.reason else ""
            context.declined.append(f"({proposal[0]}, {proposal[1]}){reason}")
        return problem.goal

    def _stages(self, problem: Problem, advisor: Advisor, run: Exploration, budget: Budget,
                started: float) -> Status:
        current = problem.start
        for stage in range(self.max_stages):
            if current == problem.goal:
                return Status.FOUND
            target = self._pick(problem, advisor, run, current, last=stage == self.max_stages - 1)
            penalty = None
            if self.adaptive_value:
                regions = advisor.reward_layout(current, target) or []
                penalty = environment_cost(problem.grid, problem.motion, current, target, regions,
                                           self.value_settings, seed=self.seed + stage)
            record = self._search(problem, current, target, penalty, budget, started, run)
            if record.status is Status.NO_PATH and target != problem.goal:
                run.fallbacks += 1  # the sub-goal cannot be reached from here: go for the goal instead
                target = problem.goal
                record = self._search(problem, current, target, penalty, budget, started, run)
            if record.status is not Status.FOUND:
                return record.status
            run.path.extend(record.path[1:])
            run.cost += record.cost
            run.subgoals.append(target)
            run.stages.append({"target": list(target), "expanded": len(record.expansion_order),
                               "path_cells": len(record.path), "jump_points": len(record.jump_points)})
            current = target
            if self.reviewer is not None and current != problem.goal:
                self.reviewer.stage_done(run)
        return Status.FOUND if current == problem.goal else Status.NO_PATH

    @staticmethod
    def _search(problem: Problem, current: Cell, target: Cell, penalty: np.ndarray | None, budget: Budget,
                started: float, run: Exploration) -> SearchRecord:
        remaining = Budget(
            max_expansions=None if budget.max_expansions is None
            else max(budget.max_expansions - len(run.expansion_order), 0),
            max_seconds=budget.max_seconds)
        record = hooked_astar(problem, current, [target], all_valid(problem), penalty, remaining, clock_start=started)
        run.expansion_order.extend(record.expansion_order)
        run.closed_cells |= record.closed_cells
        run.open_cells |= record.open_cells
        run.jump_points.extend(c for c in record.jump_points if c not in run.jump_points)
        return record
