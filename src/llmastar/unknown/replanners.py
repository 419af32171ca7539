"""Replanners: what a robot uses to plan again from where it stands on its current belief.

- RepeatedAStar (`astar`, `--replan-search backward`) starts from nothing every time: A* from the goal back
  to the robot (backward, so its g is the cost to the goal), kept going until every cell with f <= the
  robot's cost is expanded, which makes g exact on every shortest path (ties included).
- DStarLite (Koenig and Likhachev, 2002, the basic version of their Fig. 3) repairs its previous search:
  only the cells around what changed are updated, and the search continues while the top key is at most
  the robot's key (ties included, for the same reason).
Both hand their costs to graph.canonical_path, so on the same belief they send the robot the same way;
only the effort differs. PlannerReplanner runs any registry planner on the belief instead (the LLM
planners, the other classical ones, and textbook A* from the robot, `--replan-search forward`, which stops
at the goal as users' A* does and so searches less than the backward search's ties).
"""

from __future__ import annotations

import heapq
import itertools
import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import Protocol

import numpy as np

from llmastar.grid.core import Cell, Grid
from llmastar.search.motion import MotionModel
from llmastar.search.planners import Planner
from llmastar.search.problem import Problem
from llmastar.search.result import Result, Status
from llmastar.unknown.graph import TIE, FreeArray, canonical_path, edges
from llmastar.usage import LlmBudget, Usage

INF = math.inf
#: D* Lite's keys are compared to this many decimals (far above the sums' rounding noise).
KEY_DIGITS = 9


@dataclass
class Replan:
    """One plan: the path from the robot to the goal (None: no path on this belief) and its effort."""

    path: list[Cell] | None
    expanded: int
    #: Open + closed cells of this search (for D* Lite: the cells it touched).
    searched: int
    closed: set[Cell] = field(default_factory=set)
    touched: set[Cell] = field(default_factory=set)
    #: The planner's own Result, when a registry planner made the plan (LLM usage, sub-goals, ...).
    result: Result | None = None
    #: Why there is no path, when the planner said so (a stalled walk, a spent budget).
    status: Status = Status.NO_PATH


class Replanner(Protocol):
    name: str

    def plan(self, free: np.ndarray, at: Cell, goal: Cell, changed: Sequence[Cell]) -> Replan:
        """Plan from `at` on the belief `free`; `changed` are the cells whose state changed since the last call."""
        ...


@dataclass
class RepeatedAStar:
    motion: MotionModel
    name: str = "astar (repeated)"

    def plan(self, free: np.ndarray, at: Cell, goal: Cell, changed: Sequence[Cell]) -> Replan:
        grid = FreeArray(free)
        if not grid.is_free(goal) or not grid.is_free(at):
            return Replan(None, 0, 0)
        g: dict[Cell, float] = {goal: 0.0}
        closed: set[Cell] = set()
        counter = itertools.count()
        heap = [(self.motion.heuristic(goal, at), next(counter), goal)]
        bound = INF
        while heap:
            f, _, cell = heapq.heappop(heap)
            if f > bound + TIE:
                break
            if cell in closed or f > g[cell] + self.motion.heuristic(cell, at) + TIE:
                continue
            closed.add(cell)
            if cell == at:
                bound = g[cell]
            for neighbour, cost in edges(self.motion, grid, cell):
                tentative = g[cell] + cost
                if neighbour not in closed and tentative < g.get(neighbour, INF) - TIE / 2:
                    g[neighbour] = tentative
                    heapq.heappush(heap, (tentative + self.motion.heuristic(neighbour, at), next(counter), neighbour))
        if at not in closed:
            return Replan(None, len(closed), len(g), closed, set(g))
        path = canonical_path(self.motion, grid, at, goal, lambda c: g[c] if c in closed else INF)
        return Replan(path, len(closed), len(g), closed, set(g))


class DStarLite:
    """D* Lite over a copy of the belief it is told about; `plan` repairs the previous search."""

    def __init__(self, motion: MotionModel, name: str = "dstar-lite") -> None:
        self.motion, self.name = motion, name
        self._started = False

    def _setup(self, free: np.ndarray, at: Cell, goal: Cell) -> None:
        self.grid = FreeArray(free.copy())
        self.goal, self.last = goal, at
        self.km = 0.0
        self.g: dict[Cell, float] = {}
        self.rhs: dict[Cell, float] = {goal: 0.0}
        self.queued: dict[Cell, tuple[float, float]] = {}
        self.heap: list[tuple[tuple[float, float], int, Cell]] = []
        self.counter = itertools.count()
        self._push(goal, self._key(goal, at))
        self._started = True

    def _key(self, cell: Cell, at: Cell) -> tuple[float, float]:
        """Rounded, so that keys equal but for the last bits of their sums are equal in the heap too."""
        best = min(self.g.get(cell, INF), self.rhs.get(cell, INF))
        return (round(best + self.motion.heuristic(cell, at) + self.km, KEY_DIGITS), round(best, KEY_DIGITS))

    def _push(self, cell: Cell, key: tuple[float, float]) -> None:
        self.queued[cell] = key
        heapq.heappush(self.heap, (key, next(self.counter), cell))

    def _top(self) -> tuple[tuple[float, float], Cell] | None:
        while self.heap:
            key, _, cell = self.heap[0]
            if self.queued.get(cell) == key:
                return key, cell
            heapq.heappop(self.heap)  # stale: the cell was re-keyed or made consistent since
        return None

    def _update(self, cell: Cell, at: Cell) -> None:
        if cell != self.goal:
            self.rhs[cell] = min(
                (cost + self.g.get(n, INF) for n, cost in edges(self.motion, self.grid, cell)), default=INF
            )
        self.queued.pop(cell, None)
        if not math.isclose(self.g.get(cell, INF), self.rhs.get(cell, INF), abs_tol=TIE) and not (
            self.g.get(cell, INF) == INF and self.rhs.get(cell, INF) == INF
        ):
            self._push(cell, self._key(cell, at))

    def _compute(self, at: Cell, touched: set[Cell], closed: set[Cell]) -> int:
        expanded = 0
        while True:
            top = self._top()
            start_key = self._key(at, at)
            consistent = math.isclose(self.g.get(at, INF), self.rhs.get(at, INF), abs_tol=TIE) or self.g.get(
                at, INF
            ) == self.rhs.get(at, INF)
            if top is None or (top[0] > start_key and consistent):
                return expanded
            key, cell = top
            new_key = self._key(cell, at)
            if key < new_key:
                self._push(cell, new_key)
                continue
            del self.queued[cell]
            expanded += 1
            closed.add(cell)
            touched.add(cell)
            if self.g.get(cell, INF) > self.rhs.get(cell, INF):
                self.g[cell] = self.rhs[cell]
                for neighbour, _ in edges(self.motion, self.grid, cell):
                    touched.add(neighbour)
                    self._update(neighbour, at)
            else:
                self.g[cell] = INF
                self._update(cell, at)
                for neighbour, _ in edges(self.motion, self.grid, cell):
                    touched.add(neighbour)
                    self._update(neighbour, at)

    def plan(self, free: np.ndarray, at: Cell, goal: Cell, changed: Sequence[Cell]) -> Replan:
        touched: set[Cell] = set()
        closed: set[Cell] = set()
        if not self._started or goal != self.goal:
            self._setup(free, at, goal)
        else:
            self.km += self.motion.heuristic(self.last, at)
            self.last = at
            for cell in changed:
                self.grid.free[cell] = free[cell]
            for cell in changed:
                # A cell's state changes the moves into and out of it and the diagonals past its corner:
                # all of them join cells of the 3x3 block around it.
                for i in range(cell[0] - 1, cell[0] + 2):
                    for j in range(cell[1] - 1, cell[1] + 2):
                        if self.grid.in_bounds((i, j)):
                            self._update((i, j), at)
        expanded = self._compute(at, touched, closed)
        if self.g.get(at, INF) == INF or not self.grid.is_free(at):
            return Replan(None, expanded, len(touched), closed, touched)
        path = canonical_path(self.motion, self.grid, at, goal, lambda c: self.g.get(c, INF))
        return Replan(path, expanded, len(touched), closed, touched)


@dataclass
class PlannerReplanner:
    """Any registry planner, given the belief as its map and the robot's cell as its start. The LLM budget
    is the walk's: each plan is built with what the plans before it left (`build` takes that budget)."""

    build: Callable[[LlmBudget], Planner]
    motion: MotionModel
    name: str
    budget: LlmBudget = LlmBudget()
    used: Usage = Usage()

    def remaining(self) -> LlmBudget:
        return self.budget.less(self.used)

    def plan(self, free: np.ndarray, at: Cell, goal: Cell, changed: Sequence[Cell]) -> Replan:
        planner = self.build(self.remaining())
        result = planner.plan(Problem(Grid(free, "belief"), at, goal, self.motion), trace=True)
        closed: set[Cell] = set()
        opened: set[Cell] = set()
        if result.trace is not None:
            closed = {(int(i), int(j)) for i, j in np.argwhere(result.trace.closed_mask)}
            opened = {(int(i), int(j)) for i, j in np.argwhere(result.trace.open_mask)}
        searched = result.stats.open_size + result.stats.closed_size
        if result.stats.accessed is not None:
            searched = result.stats.accessed
        self.used += result.stats.llm
        path = list(result.path) if result.found else None
        return Replan(path, result.stats.expanded, searched, closed, opened, result, result.status)
