"""Run the compiled kernel for one problem, under a budget, and turn its arrays into a Result."""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np

from llmastar.search import kernel
from llmastar.search.budget import Budget
from llmastar.search.problem import Problem
from llmastar.search.result import Result, SearchStats, Status, Trace

#: Expansions between clock checks when a time budget is set: about a millisecond of work.
CHUNK = 20_000


@dataclass(frozen=True)
class Ranking:
    """How open cells are ordered: key = g_weight * g + h_weight * h, or the authors' seed ranking."""

    g_weight: float = 1.0
    h_weight: float = 1.0
    seed: bool = False


_warm = False


def _warm_up() -> None:
    """Load the cached machine code on a 1x1 grid so the first real query's timing excludes it."""
    global _warm
    if _warm:
        return
    from llmastar.grid.core import Grid

    _warm = True
    tiny = Problem(Grid(np.ones((1, 1), dtype=bool), "warm-up"), (0, 0), (0, 0))
    run_best_first("warm-up", tiny, Ranking(), Budget(max_seconds=1.0))


def run_best_first(name: str, problem: Problem, ranking: Ranking, budget: Budget = Budget(),
                   trace: bool = False) -> Result:
    wall_start = time.perf_counter()
    invalid = problem.invalid_status()
    if invalid is not None:
        return Result(name, invalid, stats=SearchStats(wall_s=time.perf_counter() - wall_start))
    _warm_up()
    grid, motion = problem.grid, problem.motion
    free = np.ascontiguousarray(grid.free, dtype=np.uint8)
    width = grid.width
    n_cells = grid.height * width
    start = problem.start[0] * width + problem.start[1]
    goal = problem.goal[0] * width + problem.goal[1]
    g = np.full(n_cells, np.inf)
    parent = np.empty(n_cells, dtype=np.int64)
    state = np.zeros(n_cells, dtype=np.uint8)
    order = np.empty(n_cells, dtype=np.int64)
    capacity = len(motion.moves) * n_cells + 1
    k1, k2 = np.empty(capacity), np.empty(capacity)
    cells = np.empty(capacity, dtype=np.int64)
    counters = np.zeros(4, dtype=np.int64)
    moves = motion.moves_array()
    h_code = motion.heuristic_code
    corner_cutting = motion.corner_cutting or ranking.seed

    search_start = time.perf_counter()
    kernel.start_search(free, start, goal, h_code, ranking.g_weight, ranking.h_weight, ranking.seed,
                        g, parent, state, k1, k2, cells, counters)
    expansion_cap = budget.max_expansions if budget.max_expansions is not None else n_cells + 1
    deadline = None if budget.max_seconds is None else search_start + budget.max_seconds
    status = Status.NO_PATH
    while True:
        limit = expansion_cap if deadline is None else min(expansion_cap, int(counters[kernel.EXPANDED]) + CHUNK)
        code = kernel.advance(free, start, goal, moves, corner_cutting, motion.diagonal_cost, h_code,
                              ranking.g_weight, ranking.h_weight, ranking.seed, limit,
                              g, parent, state, order, k1, k2, cells, counters)
        if code == kernel.FOUND:
            status = Status.FOUND
            break
        if code == kernel.EXHAUSTED:
            status = Status.NO_PATH
            break
        if counters[kernel.EXPANDED] >= expansion_cap:
            status = Status.BUDGET_EXPANSIONS
            break
        if deadline is not None and time.perf_counter() >= deadline:
            status = Status.BUDGET_SECONDS
            break
    search_s = time.perf_counter() - search_start

    path: tuple[tuple[int, int], ...] = ()
    cost = float("inf")
    if status is Status.FOUND:
        flat = kernel.trace_path(parent, start, goal)
        path = tuple((int(c) // width, int(c) % width) for c in flat)
        cost = float(g[goal])
    expanded = int(counters[kernel.EXPANDED])
    open_size = int(np.count_nonzero(state == kernel.OPEN))
    closed_size = int(np.count_nonzero(state == kernel.CLOSED))
    search_trace = None
    if trace:
        expanded_cells = order[:expanded]
        search_trace = Trace(
            expansion_order=np.stack([expanded_cells // width, expanded_cells % width], axis=1),
            open_mask=(state == kernel.OPEN).reshape(grid.shape),
            closed_mask=(state == kernel.CLOSED).reshape(grid.shape),
        )
    stats = SearchStats(expanded=expanded, open_size=open_size, closed_size=closed_size,
                        search_s=search_s, wall_s=time.perf_counter() - wall_start)
    return Result(name, status, path, cost, stats, search_trace)
