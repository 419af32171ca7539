"""Steering as an advisor wrapper: `Reviewed(problem, advisor, person)` puts a person between any
advisor and any advised planner. Each proposal goes to the person, who accepts, declines (with a
reason), edits or stops; what they said travels with every later question, so the advisor hears it.
With no advisor inside, the person answers every question alone (`--advisor person`).

Sub-goals, moves and waypoints are reviewed; reward layouts are not (rectangles are no thing to judge
one by one), but they are asked with the person's words like every other question.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Literal, Protocol

from llmastar.advice.advisor import (
    Advisor,
    AnyQuestion,
    MoveQuestion,
    PathQuestion,
    Progress,
    Question,
    Region,
    RewardQuestion,
    Steering,
    SubgoalQuestion,
    WaypointQuestion,
    usable_subgoal,
    with_steering,
)
from llmastar.grid.core import Cell, cell_text
from llmastar.search.motion import DIRECTIONS as DIRECTION_DELTAS
from llmastar.search.problem import Problem
from llmastar.usage import Usage

Action = Literal["accept", "decline", "edit", "guide", "show", "stop", "interrupt"]
ACTIONS: tuple[str, ...] = ("accept", "decline", "edit", "guide", "show", "stop", "interrupt")
#: Proposals of one question a person may decline before the planner's own choice is taken.
MAX_DECLINES = 5
PERSON_LABEL = "person"


class StopPlanning(Exception):
    """The person stopped the run; the planner returns what it has with status stopped."""


@dataclass(frozen=True)
class Decision:
    """What a person says. A planner sees accept, decline (`text` is the reason), edit (`cell` moves a
    sub-goal, `cells` are the moves or waypoints kept) and stop; the session handles the rest."""

    action: Action
    cell: Cell | None = None
    text: str = ""
    cells: tuple[Cell, ...] = ()

    def to_json(self) -> dict:
        return {
            "action": self.action,
            "cell": list(self.cell) if self.cell else None,
            "text": self.text,
            "cells": [list(c) for c in self.cells],
        }

    @staticmethod
    def from_json(data: dict) -> Decision:
        cell = data.get("cell")
        cells = tuple((int(c[0]), int(c[1])) for c in data.get("cells") or [])
        return Decision(data["action"], (int(cell[0]), int(cell[1])) if cell else None, data.get("text", ""), cells)


ProposalKind = Literal["moves", "subgoal", "waypoints"]


@dataclass(frozen=True)
class Proposal:
    """What the person is shown: the question, the answer the planner would use, and whether that answer
    is the advisor's (False: the advisor gave nothing usable, so this is the planner's own fallback)."""

    kind: ProposalKind
    question: Question
    cells: tuple[Cell, ...]
    from_advisor: bool
    usage: Usage


class Person(Protocol):
    """A person in the loop, through a session engine; every method runs in the planner's thread."""

    def review(self, proposal: Proposal) -> Decision:
        """Accept, decline, edit or stop (a stop makes the wrapper raise StopPlanning)."""
        ...

    def guidance(self) -> Sequence[str]:
        """What the person typed since the last call."""
        ...

    def observe(self, progress: Progress) -> None:
        """Told what the planner did; may raise StopPlanning when the person has stopped the run."""
        ...


def _move_names(cell: Cell, cells: Sequence[Cell]) -> str:
    names = {delta: name for name, delta in DIRECTION_DELTAS.items()}
    return ", ".join(names.get((c[0] - cell[0], c[1] - cell[1]), cell_text(c)) for c in cells)


def _because(decision: Decision) -> str:
    return f": {decision.text}" if decision.text else ""


class Reviewed:
    """Any advisor (or none) with a person reviewing its proposals; itself an Advisor."""

    def __init__(self, problem: Problem, inner: Advisor | None, person: Person) -> None:
        self.problem, self.inner, self.person = problem, inner, person
        self.label = f"{inner.label}, steered by a person" if inner is not None else PERSON_LABEL
        self._guidance: list[str] = []
        self._declined: list[str] = []
        self._edits: list[str] = []

    def _steer(self, question: AnyQuestion) -> AnyQuestion:
        self._guidance.extend(self.person.guidance())
        return with_steering(question, Steering(tuple(self._guidance), tuple(self._declined), tuple(self._edits)))

    def _review(self, kind: ProposalKind, question: Question, cells: Sequence[Cell], from_advisor: bool) -> Decision:
        decision = self.person.review(Proposal(kind, question, tuple(cells), from_advisor, self.usage()))
        if decision.action == "stop":
            raise StopPlanning()
        return decision

    def moves(self, question: MoveQuestion) -> Sequence[Cell] | None:
        question = self._steer(question)
        proposed = set((self.inner.moves(question) if self.inner is not None else None) or [])
        chosen = [n for n in question.valid if n in proposed]
        decision = self._review("moves", question, chosen or question.valid, bool(chosen))
        here = question.cell
        if decision.action == "decline":
            self._declined.append(
                f"the moves {_move_names(here, chosen or question.valid)} from {cell_text(here)}{_because(decision)}"
            )
            return list(question.valid)
        if decision.action == "edit":
            edited = [n for n in question.valid if n in decision.cells]
            if edited:
                self._edits.append(
                    f"at {cell_text(here)} the moves {_move_names(here, chosen or question.valid)} -> "
                    f"{_move_names(here, edited)}"
                )
                return edited
        return chosen or None  # None: the planner takes its fallback and counts it

    def subgoal(self, question: SubgoalQuestion) -> Cell | None:
        for attempt in range(MAX_DECLINES + 1):
            asked = self._steer(question)
            proposal = self.inner.subgoal(asked) if self.inner is not None and attempt < MAX_DECLINES else None
            usable = usable_subgoal(self.problem.grid, asked, proposal)
            shown = proposal if usable and proposal is not None else asked.goal
            decision = self._review("subgoal", asked, (shown,), usable)
            if decision.action == "edit" and decision.cell is not None:
                self._edits.append(f"sub-goal {cell_text(shown)} -> {cell_text(decision.cell)}")
                return decision.cell
            if decision.action == "decline" and attempt < MAX_DECLINES:
                self._declined.append(f"{cell_text(shown)}{_because(decision)}")
                continue
            return proposal if usable else None
        return None

    def waypoints(self, question: WaypointQuestion) -> Sequence[Cell] | None:
        for attempt in range(MAX_DECLINES + 1):
            asked = self._steer(question)
            proposed = list(
                (self.inner.waypoints(asked) if self.inner is not None and attempt < MAX_DECLINES else None) or []
            )
            decision = self._review("waypoints", asked, proposed, bool(proposed))
            if decision.action == "edit":
                self._edits.append(
                    f"waypoints {' '.join(map(cell_text, proposed)) or 'none'} -> "
                    f"{' '.join(map(cell_text, decision.cells)) or 'none'}"
                )
                return list(decision.cells)
            if decision.action == "decline" and attempt < MAX_DECLINES:
                self._declined.append(f"waypoints {' '.join(map(cell_text, proposed)) or 'none'}{_because(decision)}")
                continue
            return proposed or None
        return None

    def path(self, question: PathQuestion) -> Sequence[Cell] | None:
        """Not reviewed (llm-direct is not steerable), but what the person said goes with it."""
        asked = self._steer(question)
        return self.inner.path(asked) if self.inner is not None else None

    def reward_layout(self, question: RewardQuestion) -> Sequence[Region] | None:
        asked = self._steer(question)
        return self.inner.reward_layout(asked) if self.inner is not None else None

    def observe(self, progress: Progress) -> None:
        if self.inner is not None:
            self.inner.observe(progress)
        self.person.observe(progress)

    def usage(self) -> Usage:
        return self.inner.usage() if self.inner is not None else Usage()
