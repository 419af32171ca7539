"""Every planner selectable by name: the classical ones and those that consult an advisor."""

from __future__ import annotations

import difflib
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

from llmastar.errors import InputError
from llmastar.llm.spec import LlmSettings
from llmastar.planners.advisor import Advisor, AdvisorFactory
from llmastar.planners.hierarchical import DEFAULT_MAX_STAGES, HierarchicalLlmAStar
from llmastar.planners.llm_greedy import LlmGreedy
from llmastar.planners.llm_step import LlmStepAStar
from llmastar.planners.waypoints import LlmWaypoints
from llmastar.search.planners import PLANNER_HELP, PLANNERS, Planner, get_planner
from llmastar.search.problem import Problem

ADVISED_HELP: dict[str, str] = {
    "llm-astar-step": "the paper's LLM A*: the advisor names the moves worth taking at each expanded cell",
    "llm-greedy": "the paper's LLM Greedy: step to the proposed neighbour nearest the goal, no backtracking",
    "llm-astar": "the paper's hierarchical planner: advisor sub-goals, A* stages, jump points, learned value",
    "llm-waypoints": "Meng et al.'s LLM-A* (EMNLP 2024): one call for waypoints, A* switching targets",
    "ppo": "the paper's PPO baseline: the greedy roll-out of --model MODEL.zip (or trained on the fly)",
}
ALL_HELP = {**PLANNER_HELP, **ADVISED_HELP}
ADVISORS = ("llm", "oracle")


@dataclass(frozen=True)
class PlannerOptions:
    ranking: str = "textbook"
    weight: float = 2.0
    advisor: str = "llm"
    llm: LlmSettings = LlmSettings()
    obstacle_style: str = "auto"
    history: int = 0
    max_stages: int = DEFAULT_MAX_STAGES
    adaptive_value: bool = True
    max_steps: int | None = None
    seed: int = 0
    model: Path | None = None
    ppo_episodes: int = 2000


def advisor_factory(options: PlannerOptions) -> AdvisorFactory:
    if options.advisor == "oracle":
        from llmastar.planners.oracle import OracleAdvisor

        return OracleAdvisor
    if options.advisor != "llm":
        raise InputError(f"unknown advisor '{options.advisor}'; use 'llm' or 'oracle'.")
    from llmastar.llm.obstacles import choose_style
    from llmastar.llm.spec import build_backend, build_client
    from llmastar.planners.llm_advisor import LlmAdvisor

    build_backend(options.llm)  # load or reach the model now, so a bad spec fails before any planning

    def make(problem: Problem) -> Advisor:
        choose_style(problem.grid, options.obstacle_style)
        return LlmAdvisor(build_client(options.llm), problem, options.obstacle_style, options.history)

    return make


ADVISED: dict[str, Callable[[AdvisorFactory, PlannerOptions], Planner]] = {
    "llm-astar-step": lambda f, o: LlmStepAStar(f),
    "llm-greedy": lambda f, o: LlmGreedy(f, max_steps=o.max_steps),
    "llm-astar": lambda f, o: HierarchicalLlmAStar(f, max_stages=o.max_stages, adaptive_value=o.adaptive_value,
                                                   seed=o.seed),
    "llm-waypoints": lambda f, o: LlmWaypoints(f),
}


def check_planner_name(name: str) -> None:
    """Refuse an unknown planner name with a 'did you mean' hint."""
    known = [*PLANNERS, *ADVISED, "ppo"]
    if name not in known:
        close = difflib.get_close_matches(name, known, n=1)
        hint = f"did you mean '{close[0]}'?" if close else f"choose one of {', '.join(known)}."
        raise InputError(f"unknown planner '{name}'; {hint}")


def make_planner(name: str, options: PlannerOptions = PlannerOptions()) -> Planner:
    """A planner by name; unknown names get a 'did you mean' hint."""
    check_planner_name(name)
    if name in PLANNERS:
        return get_planner(name, ranking=options.ranking, weight=options.weight)
    if name == "ppo":
        from llmastar.rl.planner import PpoPlanner

        if options.model is not None and not options.model.is_file():
            raise InputError(f"the PPO model {options.model} does not exist; train one with `llmastar train-ppo`.")
        return PpoPlanner(options.model, options.ppo_episodes, options.seed)
    build = ADVISED[name]
    if options.max_stages < 1:
        raise InputError(f"--max-stages must be at least 1, not {options.max_stages}.")
    return build(advisor_factory(options), options)
