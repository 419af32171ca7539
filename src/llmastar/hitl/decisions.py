"""The person's decisions, parsed and checked before they reach the planner."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

from llmastar.grid.core import Cell, Grid

Action = Literal["accept", "decline", "edit", "guide", "show", "stop", "interrupt"]
ACTIONS: tuple[str, ...] = ("accept", "decline", "edit", "guide", "show", "stop", "interrupt")
#: Longest guidance or reason kept, so a pasted essay cannot flood the prompts.
MAX_TEXT = 300


@dataclass(frozen=True)
class Decision:
    """`cell` moves a sub-goal; `cells` are the moves kept from a set of proposed moves."""

    action: Action
    cell: Cell | None = None
    text: str = ""
    cells: tuple[Cell, ...] = ()

    def to_json(self) -> dict:
        return {"action": self.action, "cell": list(self.cell) if self.cell else None, "text": self.text,
                "cells": [list(c) for c in self.cells]}

    @staticmethod
    def from_json(data: dict) -> Decision:
        cell = data.get("cell")
        cells = tuple((int(c[0]), int(c[1])) for c in data.get("cells") or [])
        return Decision(data["action"], (int(cell[0]), int(cell[1])) if cell else None, data.get("text", ""), cells)


def edit_problem(grid: Grid, cell: Cell) -> str | None:
    """Why a sub-goal cannot be moved to `cell`, or None when it can."""
    if not grid.in_bounds(cell):
        return f"({cell[0]}, {cell[1]}) is off the {grid.height}x{grid.width} map; the proposal is unchanged."
    if not grid.is_free(cell):
        return f"({cell[0]}, {cell[1]}) is an obstacle; the proposal is unchanged."
    return None


def _as_cell(value: object) -> Cell:
    try:
        return int(value[0]), int(value[1])  # type: ignore[index]
    except (TypeError, ValueError, IndexError, KeyError):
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
    return Decision(action, cell, text, cells)  # type: ignore[arg-type]
