"""Meng et al.'s LLM-A* (EMNLP 2024): one question for waypoints, then A* switching targets."""

from __future__ import annotations

from llmastar.catalog.advised import ADVISED_SHARED, AdvisedRanking, ranking_field
from llmastar.catalog.entry import COST_OPTIONS, Options, Parts, PlannerEntry
from llmastar.search.planners import Planner


class WaypointsOptions(Options):
    ranking: AdvisedRanking = ranking_field()


def _build(options: WaypointsOptions, parts: Parts) -> Planner:
    from llmastar.planners.waypoints import LlmWaypoints

    return LlmWaypoints(parts.advisor(), ranking=options.ranking)


ENTRY = PlannerEntry(
    "llm-waypoints",
    "Meng et al.'s LLM-A* (EMNLP 2024): one call for waypoints, A* switching targets",
    _build,
    WaypointsOptions,
    ADVISED_SHARED | COST_OPTIONS,
    needs_advisor=True,
    steerable=True,
    asks=frozenset({"waypoints"}),
)
