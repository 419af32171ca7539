"""The pure-LLM baseline (the paper's Fig. 1): the LLM writes the whole path in one reply."""

from __future__ import annotations

from llmastar.catalog.entry import ADVISOR_OPTIONS, SENSING_OPTIONS, NoOptions, Parts, PlannerEntry
from llmastar.search.planners import Planner


def _build(options: NoOptions, parts: Parts) -> Planner:
    from llmastar.planners.llm_direct import LlmDirect

    return LlmDirect(parts.advisor())


ENTRY = PlannerEntry(
    "llm-direct",
    "the pure-LLM baseline (the paper's Fig. 1): the LLM writes the whole path in one reply, checked move by "
    "move and not repaired",
    _build,
    shared=ADVISOR_OPTIONS | SENSING_OPTIONS,
    needs_advisor=True,
    walker=True,
    asks=frozenset({"path"}),
)
