"""The Advisor contract: what an LLM planner may ask, and what it is told back.

Answers are suggestions. Planners validate every one against the grid and fall back when an answer
is unusable, so an advisor can be wrong, hostile or silent without breaking a path.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import Protocol

from llmastar.grid.core import Cell
from llmastar.search.problem import Problem


@dataclass(frozen=True)
class Region:
    """Inclusive rectangle of cells the advisor wants preferred (+1) or avoided (-1)."""

    top: int
    left: int
    bottom: int
    right: int
    value: float


@dataclass
class StageContext:
    """The exploration history given to the advisor when it picks the next sub-goal."""

    current: Cell
    goal: Cell
    subgoals: list[Cell] = field(default_factory=list)
    explored: str = "nothing yet"
    key_points: list[Cell] = field(default_factory=list)
    guidance: list[str] = field(default_factory=list)
    declined: list[str] = field(default_factory=list)


@dataclass
class AdvisorUsage:
    calls: int = 0
    prompt_tokens: int = 0
    completion_tokens: int = 0
    seconds: float = 0.0


class Advisor(Protocol):
    #: How the advisor is named in every output (an LLM's model, or "oracle (upper bound, not an LLM)").
    label: str

    def moves(self, cell: Cell, parent: Cell | None) -> Sequence[Cell] | None:
        """Neighbour cells worth entering from `cell`; None when no usable answer came back."""
        ...

    def subgoal(self, context: StageContext) -> Cell | None: ...

    def waypoints(self) -> Sequence[Cell] | None: ...

    def reward_layout(self, current: Cell, subgoal: Cell) -> Sequence[Region] | None: ...

    def usage(self) -> AdvisorUsage: ...


#: Advisors are made per problem, because an LLM's initial prompt describes the map.
AdvisorFactory = Callable[[Problem], Advisor]
