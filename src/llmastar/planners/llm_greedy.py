"""The paper's LLM Greedy: step to the proposed valid neighbour nearest the goal; no open list, no
backtracking. It can loop or stall, so it stops with a status when a state repeats or steps run out."""

from __future__ import annotations

import time
from dataclasses import dataclass

from llmastar.errors import LlmBudgetSpent
from llmastar.grid.core import Cell
from llmastar.planners.advisor import AdvisorFactory
from llmastar.planners.outcome import advised_result
from llmastar.search.budget import Budget
from llmastar.search.problem import Problem
from llmastar.search.result import Result, Status


def default_step_limit(problem: Problem) -> int:
    """Four times the map's perimeter: far more than any sensible walk on the paper's maps."""
    return 4 * (problem.grid.height + problem.grid.width)


@dataclass(frozen=True)
class LlmGreedy:
    advisor_factory: AdvisorFactory
    max_steps: int | None = None
    name: str = "llm-greedy"

    def plan(self, problem: Problem, budget: Budget = Budget(), trace: bool = False) -> Result:
        started = time.perf_counter()
        invalid = problem.invalid_status()
        if invalid is not None:
            return Result(self.name, invalid)
        advisor = self.advisor_factory(problem)
        grid, motion = problem.grid, problem.motion
        limit = self.max_steps or default_step_limit(problem)
        if budget.max_expansions is not None:
            limit = min(limit, budget.max_expansions)
        walk: list[Cell] = [problem.start]
        accessed: set[Cell] = {problem.start}
        seen_states: set[tuple[Cell, Cell | None]] = set()
        fallbacks = 0
        status = Status.STALLED
        parent: Cell | None = None
        try:
            while True:
                cell = walk[-1]
                if cell == problem.goal:
                    status = Status.FOUND
                    break
                if len(walk) > limit or (cell, parent) in seen_states:
                    break  # a repeated (cell, came-from) state would repeat the same choices forever
                if budget.max_seconds is not None and time.perf_counter() - started >= budget.max_seconds:
                    status = Status.BUDGET_SECONDS
                    break
                seen_states.add((cell, parent))
                valid = motion.neighbours(grid, cell)
                proposed = set(advisor.moves(cell, parent) or [])
                options = [n for n in valid if n in proposed]
                if not options:
                    fallbacks += 1
                    options = valid
                if not options:
                    break  # boxed in: no move at all
                accessed.update(options)
                parent = cell
                walk.append(min(options, key=lambda n: motion.heuristic(n, problem.goal)))
        except LlmBudgetSpent:
            status = Status.BUDGET_LLM
        cost = motion.path_cost(walk)
        result = advised_result(self.name, problem, advisor, status, walk, cost, walk, set(), set(walk), started,
                                fallbacks, trace, accessed=len(accessed),
                                extras={"walk_steps": len(walk) - 1})
        return result
