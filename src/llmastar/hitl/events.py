"""The session's events as JSON-ready dicts: what the terminal prints, the page draws and transcripts keep."""

from __future__ import annotations

from typing import Any

from llmastar.advice.advisor import MoveQuestion, SubgoalQuestion
from llmastar.advice.steering import Proposal
from llmastar.search.problem import Problem

FINISHED_KEYS = (
    "status",
    "found",
    "path",
    "path_length",
    "mdt",
    "search_complexity",
    "cost",
    "llm_calls",
    "prompt_tokens",
    "completion_tokens",
    "fallbacks",
)


def proposal_event(proposal: Proposal, index: int, problem: Problem) -> dict[str, Any]:
    """`cells` are what to mark on the map; `cell` is the sub-goal, or the cell the moves leave from."""
    question, usage = proposal.question, proposal.usage
    cells = [list(c) for c in proposal.cells]
    event: dict[str, Any] = {
        "type": "proposal",
        "kind": proposal.kind,
        "index": index,
        "cells": cells,
        "from_advisor": proposal.from_advisor,
        "declined_so_far": list(question.steering.declined),
        "llm_calls": usage.calls,
        "prompt_tokens": usage.prompt_tokens,
        "completion_tokens": usage.completion_tokens,
    }
    if isinstance(question, MoveQuestion):
        here = question.cell
        costs = [round(problem.motion.step_cost((c[0] - here[0], c[1] - here[1])), 4) for c in proposal.cells]
        event.update(
            cell=list(here), current=list(here), moves=cells, costs=costs, valid=[list(c) for c in question.valid]
        )
    elif isinstance(question, SubgoalQuestion):
        target = proposal.cells[0]
        event.update(
            cell=list(target),
            current=list(question.current),
            distance=round(problem.motion.heuristic(question.current, target), 4),
        )
    else:
        event.update(cell=list(problem.start), current=list(problem.start))
    return event


def finished_event(record: dict[str, Any]) -> dict[str, Any]:
    return {"type": "finished", **{k: record[k] for k in FINISHED_KEYS}}
