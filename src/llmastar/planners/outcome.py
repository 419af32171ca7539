"""Turn what an advised search did into the Result every planner returns, checking the path first."""

from __future__ import annotations

import time
from collections.abc import Iterable, Sequence
from typing import Any

import numpy as np

from llmastar.grid.core import Cell, Grid
from llmastar.planners.advisor import Advisor
from llmastar.search.problem import Problem
from llmastar.search.result import Result, SearchStats, Status, Trace
from llmastar.search.validate import path_violation


def checked_path(problem: Problem, status: Status, path: Sequence[Cell]) -> tuple[Cell, ...]:
    """A found path must be valid whatever the advisor said; a violation here is a bug, never output."""
    if status is Status.FOUND:
        violation = path_violation(problem, path)
        if violation is not None:
            raise AssertionError(f"an advised planner produced an invalid path: {violation}")
    return tuple(path)


def make_trace(grid: Grid, expansion_order: Sequence[Cell], open_cells: Iterable[Cell]) -> Trace:
    closed = np.zeros(grid.shape, dtype=bool)
    for cell in expansion_order:
        closed[cell] = True
    opened = np.zeros(grid.shape, dtype=bool)
    for cell in open_cells:
        opened[cell] = True
    order = np.array(expansion_order, dtype=np.int64).reshape(-1, 2)
    return Trace(expansion_order=order, open_mask=opened & ~closed, closed_mask=closed)


def advised_result(name: str, problem: Problem, advisor: Advisor, status: Status, path: Sequence[Cell],
                   cost: float, expansion_order: Sequence[Cell], open_cells: set[Cell], closed_cells: set[Cell],
                   started: float, fallbacks: int, trace: bool, accessed: int | None = None,
                   extras: dict[str, Any] | None = None) -> Result:
    usage = advisor.usage()
    wall = time.perf_counter() - started
    stats = SearchStats(expanded=len(expansion_order), open_size=len(open_cells - closed_cells),
                        closed_size=len(closed_cells), search_s=max(wall - usage.seconds, 0.0), wall_s=wall,
                        llm_calls=usage.calls, prompt_tokens=usage.prompt_tokens,
                        completion_tokens=usage.completion_tokens, llm_seconds=usage.seconds,
                        fallbacks=fallbacks, accessed=accessed)
    search_trace = make_trace(problem.grid, expansion_order, open_cells) if trace else None
    return Result(name, status, checked_path(problem, status, path), cost if status is Status.FOUND else float("inf"),
                  stats, search_trace, {"advisor": advisor.label, **(extras or {})})
