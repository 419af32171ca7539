"""The Planner protocol and the classical planners on the shared kernel (the full registry, advised
planners and PPO included, is llmastar.registry)."""

from __future__ import annotations

import difflib
from collections.abc import Callable
from dataclasses import dataclass
from typing import Protocol

from llmastar.errors import InputError
from llmastar.search.best_first import Ranking, run_best_first
from llmastar.search.budget import Budget
from llmastar.search.problem import Problem
from llmastar.search.result import Result


class Planner(Protocol):
    @property
    def name(self) -> str: ...

    def plan(self, problem: Problem, budget: Budget = Budget(), trace: bool = False) -> Result: ...


@dataclass(frozen=True)
class BestFirstPlanner:
    """A classical planner: a name and a ranking of open cells on the shared kernel."""

    name: str
    ranking: Ranking

    def plan(self, problem: Problem, budget: Budget = Budget(), trace: bool = False) -> Result:
        return run_best_first(self.name, problem, self.ranking, budget, trace)


PlannerFactory = Callable[..., Planner]


RANKINGS = ("textbook", "seed", "seed-reparent")


def check_ranking(ranking: str) -> str:
    """'textbook' (f = g + h), 'seed' (the authors' ranking) or 'seed-reparent' (it, with their re-parenting of
    open cells); anything else is refused in one sentence."""
    if ranking not in RANKINGS:
        raise InputError(f"unknown ranking '{ranking}'; use 'textbook', 'seed' or 'seed-reparent'.")
    return ranking


def _astar(ranking: str = "textbook", **_: object) -> Planner:
    chosen = check_ranking(ranking)
    if chosen == "seed":
        return BestFirstPlanner("astar-seed", Ranking(seed=True))
    if chosen == "seed-reparent":
        return BestFirstPlanner("astar-seed-reparent", Ranking(seed=True, reparent=True))
    return BestFirstPlanner("astar", Ranking())


def _wastar(weight: float = 2.0, **_: object) -> Planner:
    if not weight >= 1.0:
        raise InputError(f"the weighted A* weight must be at least 1, not {weight}.")
    return BestFirstPlanner("wastar", Ranking(h_weight=weight))


def _jps() -> Planner:
    from llmastar.search.jps import JumpPointSearch

    return JumpPointSearch()


CLASSICAL: dict[str, PlannerFactory] = {
    "astar": _astar,
    "dijkstra": lambda **_: BestFirstPlanner("dijkstra", Ranking(h_weight=0.0)),
    "wastar": _wastar,
    "gbfs": lambda **_: BestFirstPlanner("gbfs", Ranking(g_weight=0.0)),
    "jps": lambda **_: _jps(),
}

PLANNER_HELP: dict[str, str] = {
    "astar": "textbook A* (g + h); --ranking seed ranks open cells as the authors' code did (seed-reparent: and "
    "re-parents them as it did)",
    "dijkstra": "uniform-cost search (A* with a zero heuristic)",
    "wastar": "weighted A* (g + w*h), at most w times the optimal cost; --weight, default 2",
    "gbfs": "greedy best-first search (h only); fast, not optimal",
    "jps": "jump point search: A*'s optimal paths, expanding only jump points (8-connected, octile, no corner cutting)",
}


def classical_planner(name: str, **options: object) -> Planner:
    """A classical planner by name; unknown names get a 'did you mean' hint."""
    factory = CLASSICAL.get(name)
    if factory is None:
        close = difflib.get_close_matches(name, list(CLASSICAL), n=1)
        hint = f"did you mean '{close[0]}'?" if close else f"choose one of {', '.join(CLASSICAL)}."
        raise InputError(f"unknown classical planner '{name}'; {hint}")
    return factory(**options)
