"""What a reviewer (a person, through the session engine) answers to a planner's proposal."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

from llmastar.grid.core import Cell


@dataclass(frozen=True)
class Verdict:
    """accept the proposal; decline it (with a reason); edit it (a sub-goal `cell`, or the move `cells`);
    or stop the run."""

    action: Literal["accept", "decline", "edit", "stop"]
    cell: Cell | None = None
    reason: str = ""
    cells: tuple[Cell, ...] = ()


class StopPlanning(Exception):
    """The reviewer stopped the run; the planner returns what it has with status stopped."""
