"""A Problem is the query: a grid, a start, a goal and a motion model."""

from __future__ import annotations

from dataclasses import dataclass, field

from llmastar.grid.core import Cell, Grid
from llmastar.search.motion import MotionModel
from llmastar.search.result import Status


@dataclass(frozen=True)
class Problem:
    grid: Grid
    start: Cell
    goal: Cell
    motion: MotionModel = field(default_factory=MotionModel)

    def invalid_status(self) -> Status | None:
        """The status for a query that cannot be searched at all, or None when it can."""
        if not self.grid.in_bounds(self.start):
            return Status.START_OFF_MAP
        if not self.grid.in_bounds(self.goal):
            return Status.GOAL_OFF_MAP
        if not self.grid.is_free(self.start):
            return Status.START_BLOCKED
        if not self.grid.is_free(self.goal):
            return Status.GOAL_BLOCKED
        return None
