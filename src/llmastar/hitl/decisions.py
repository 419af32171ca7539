"""The person's decisions, parsed and checked before they reach the planner."""

from __future__ import annotations

from typing import cast

from llmastar.advice.steering import ACTIONS, Action, Decision
from llmastar.grid.core import Cell, Grid

#: Longest guidance or reason kept, so a pasted essay cannot flood the prompts.
MAX_TEXT = 300


def edit_problem(grid: Grid, cell: Cell) -> str | None:
    """Why a sub-goal or waypoint cannot be moved to `cell`, or None when it can."""
    if not grid.in_bounds(cell):
        return f"({cell[0]}, {cell[1]}) is off the {grid.height}x{grid.width} map; the proposal is unchanged."
    if not grid.is_free(cell):
        return f"({cell[0]}, {cell[1]}) is an obstacle; the proposal is unchanged."
    return None


def _as_cell(value: object) -> Cell:
    if not isinstance(value, list | tuple) or len(value) != 2:
        raise ValueError("edit needs a cell: row and column.")
    try:
        return int(value[0]), int(value[1])
    except (TypeError, ValueError):
        raise ValueError("edit needs a cell: row and column.") from None


def parse_decision(data: dict) -> Decision:
    """A decision from JSON-like input; raises ValueError with a sentence for the person."""
    action = str(data.get("action", "")).strip().lower()
    if action not in ACTIONS:
        raise ValueError(f"unknown action '{action}'; use one of {', '.join(ACTIONS)}.")
    cell: Cell | None = None
    cells: tuple[Cell, ...] = ()
    if action == "edit":
        listed = data.get("cells")
        if isinstance(listed, list) and listed:
            cells = tuple(_as_cell(c) for c in listed[:8])
            cell = cells[0]
        else:
            cell = _as_cell(data.get("cell"))
            cells = (cell,)
    text = str(data.get("text") or "")[:MAX_TEXT].strip()
    if action == "guide" and not text:
        raise ValueError("guide needs some words, for example 'go through the lower door'.")
    return Decision(cast(Action, action), cell, text, cells)
