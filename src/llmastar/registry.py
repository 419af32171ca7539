"""Every planner the command line offers, by name, with its capabilities as data: the one registry the
CLI, the benchmarks, the web page and Python users read.

    import llmastar
    planner = llmastar.get_planner("llm-astar", advisor="oracle")
    planner = llmastar.get_planner("llm-astar-step", llm="openai:qwen2.5:7b")
"""

from __future__ import annotations

import dataclasses
import difflib
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from llmastar.errors import InputError
from llmastar.llm.spec import LlmSettings
from llmastar.planners.env_value import DEFAULT_ENV_VALUE, ENV_VALUE_CHOICES
from llmastar.planners.hierarchical import DEFAULT_MAX_STAGES
from llmastar.search.planners import CLASSICAL, PLANNER_HELP, Planner, check_ranking, classical_planner
from llmastar.search.problem import Problem

if TYPE_CHECKING:
    from llmastar.planners.advisor import Advisor, AdvisorFactory
    from llmastar.planners.steering import Person

#: Advisor names; any other string must be an LLM spec (embedded, gguf:PATH, openai:MODEL).
ADVISOR_NAMES = ("llm", "oracle", "person")


@dataclass(frozen=True)
class PlannerOptions:
    """Everything a planner may be built with; each registry entry says which of these it reads."""

    ranking: str = "textbook"
    weight: float = 2.0
    #: "llm" (the model in `llm`), "oracle", "person" (needs `person`), an LLM spec, an Advisor, or a
    #: callable that makes one per problem.
    advisor: Any = "llm"
    llm: LlmSettings = LlmSettings()
    obstacle_style: str = "auto"
    history: int = 0
    max_stages: int = DEFAULT_MAX_STAGES
    env_value: str = DEFAULT_ENV_VALUE
    max_steps: int | None = None
    seed: int = 0
    model: Path | None = None
    ppo_episodes: int = 2000
    #: A person reviewing every proposal (a session engine); the advisor is wrapped with Reviewed.
    person: Person | None = None
    #: Terrain not seen yet: the robot senses cells within this many cells as it moves and replans.
    sensing: int | None = None
    #: "square" (every cell within the radius) or "sight" (within the radius and in line of sight).
    sensing_model: str = "square"
    #: What the robot believed before it started (possibly wrong), with --sensing: a map file or its free cells.
    prior: Path | np.ndarray | None = None
    #: astar with --sensing: "backward" (from the goal; walks as D* Lite does) or "forward" (textbook A* from
    #: the robot, stopping at the goal: the search most users would repeat).
    replan_search: str = "backward"


@dataclass(frozen=True)
class PlannerEntry:
    name: str
    help: str
    build: Callable[[PlannerOptions], Planner]
    #: The PlannerOptions fields it reads, so a caller can refuse one it would ignore.
    options: frozenset[str] = frozenset()
    needs_advisor: bool = False
    steerable: bool = False
    #: Walks without an open list; search complexity counts the cells it accessed.
    walker: bool = False
    #: Its result depends on `seed` (so benchmarks repeat it over seeds).
    seeded: bool = False
    #: Asks move questions (so `--move-advice` changes how it is advised).
    asks_moves: bool = False


#: `seed` seeds the LLM's sampling and the noisy oracle's draws.
ADVISOR_OPTIONS = frozenset({"advisor", "llm", "obstacle_style", "history", "person", "seed"})
#: Every planner but PPO can walk terrain it has not seen.
SENSING_OPTIONS = frozenset({"sensing", "sensing_model", "prior"})


def advisor_factory(options: PlannerOptions) -> AdvisorFactory:
    """The advisor the options name, made per problem, wrapped for the person when there is one."""
    inner = _inner_factory(options)
    person = options.person
    if person is None:
        if inner is None:
            raise InputError("the advisor 'person' needs a person in the loop: add --interactive.")
        return inner
    from llmastar.planners.steering import Reviewed

    return lambda problem: Reviewed(problem, inner(problem) if inner is not None else None, person)


def _inner_factory(options: PlannerOptions) -> AdvisorFactory | None:
    chosen = options.advisor
    if not isinstance(chosen, str):
        if isinstance(chosen, type) or (callable(chosen) and not hasattr(chosen, "moves")):
            return chosen  # a factory: an Advisor class or a function of the problem
        if hasattr(chosen, "moves") and hasattr(chosen, "label"):
            return lambda problem: chosen  # an Advisor the caller made, used for every problem
        raise InputError("advisor must be 'llm', 'oracle', 'person', an LLM spec, an Advisor or a factory.")
    if chosen == "person":
        return None
    if chosen == "oracle":
        from llmastar.planners.oracle import OracleAdvisor

        return OracleAdvisor
    from llmastar.planners.noisy_oracle import NoisyOracleAdvisor, is_noisy_oracle, parse_accuracy

    if is_noisy_oracle(chosen):
        accuracy = parse_accuracy(chosen)
        return lambda problem: NoisyOracleAdvisor(problem, accuracy, options.seed)
    settings = options.llm if chosen == "llm" else dataclasses.replace(options.llm, spec=chosen)
    if chosen not in ADVISOR_NAMES and not chosen.startswith(("embedded", "gguf:", "openai:")):
        raise InputError(f"unknown advisor '{chosen}'; use {', '.join(ADVISOR_NAMES)}, noisy-oracle:P or an LLM "
                         "spec (embedded, gguf:PATH, openai:MODEL).")
    from llmastar.llm.obstacles import choose_style
    from llmastar.llm.spec import build_backend, build_client
    from llmastar.planners.llm_advisor import LlmAdvisor

    build_backend(settings)  # load or reach the model now, so a bad spec fails before any planning

    def make(problem: Problem) -> Advisor:
        choose_style(problem.grid, options.obstacle_style)
        return LlmAdvisor(build_client(settings), problem, options.obstacle_style, options.history,
                          settings.move_advice)

    return make


def _llm_step(o: PlannerOptions) -> Planner:
    from llmastar.planners.llm_step import LlmStepAStar

    return LlmStepAStar(advisor_factory(o), ranking=check_ranking(o.ranking))


def _llm_greedy(o: PlannerOptions) -> Planner:
    from llmastar.planners.llm_greedy import LlmGreedy

    return LlmGreedy(advisor_factory(o), max_steps=o.max_steps)


def check_env_value(choice: str) -> str:
    if choice not in ENV_VALUE_CHOICES:
        raise InputError(f"--env-value must be one of {', '.join(ENV_VALUE_CHOICES)}, not '{choice}'.")
    return choice


def _hierarchical(o: PlannerOptions) -> Planner:
    from llmastar.planners.hierarchical import HierarchicalLlmAStar

    if o.max_stages < 1:
        raise InputError(f"--max-stages must be at least 1, not {o.max_stages}.")
    return HierarchicalLlmAStar(advisor_factory(o), max_stages=o.max_stages, env_value=check_env_value(o.env_value),
                                seed=o.seed, ranking=check_ranking(o.ranking))


def _waypoints(o: PlannerOptions) -> Planner:
    from llmastar.planners.waypoints import LlmWaypoints

    return LlmWaypoints(advisor_factory(o), ranking=check_ranking(o.ranking))


def _direct(o: PlannerOptions) -> Planner:
    from llmastar.planners.llm_direct import LlmDirect

    return LlmDirect(advisor_factory(o))


def _ppo(o: PlannerOptions) -> Planner:
    from llmastar.rl.planner import PpoPlanner

    if o.model is not None and not o.model.is_file():
        raise InputError(f"the PPO model {o.model} does not exist; train one with `llmastar train-ppo`.")
    return PpoPlanner(o.model, o.ppo_episodes, o.seed)


def _classical(name: str, reads: frozenset[str]) -> PlannerEntry:
    kernel = reads - {"replan_search"}
    return PlannerEntry(name, PLANNER_HELP[name],
                        lambda o: classical_planner(name, **{k: getattr(o, k) for k in kernel}), reads | SENSING_OPTIONS)


def _dstar_lite(o: PlannerOptions) -> Planner:
    from llmastar.unknown.planner import DStarLitePlanner

    return DStarLitePlanner()


REGISTRY: dict[str, PlannerEntry] = {entry.name: entry for entry in (
    _classical("astar", frozenset({"ranking", "replan_search"})),
    _classical("dijkstra", frozenset()),
    _classical("wastar", frozenset({"weight"})),
    _classical("gbfs", frozenset()),
    _classical("jps", frozenset()),
    PlannerEntry("dstar-lite", "D* Lite (Koenig and Likhachev 2002): with --sensing it repairs its last search "
                 "as the robot sees new cells; on a known map it is one backward search", _dstar_lite,
                 SENSING_OPTIONS),
    PlannerEntry("llm-astar-step", "the paper's LLM A*: the advisor names the moves worth taking at each "
                 "expanded cell", _llm_step, ADVISOR_OPTIONS | SENSING_OPTIONS | {"ranking"}, needs_advisor=True, steerable=True,
                 asks_moves=True),
    PlannerEntry("llm-greedy", "the paper's LLM Greedy: step to the proposed neighbour nearest the goal, no "
                 "backtracking", _llm_greedy, ADVISOR_OPTIONS | SENSING_OPTIONS | {"max_steps"}, needs_advisor=True, steerable=True,
                 walker=True, asks_moves=True),
    PlannerEntry("llm-astar", "the paper's hierarchical planner: advisor sub-goals, A* stages, jump points, "
                 "learned value", _hierarchical,
                 ADVISOR_OPTIONS | SENSING_OPTIONS | {"max_stages", "env_value", "seed", "ranking"},
                 needs_advisor=True, steerable=True, seeded=True),
    PlannerEntry("llm-waypoints", "Meng et al.'s LLM-A* (EMNLP 2024): one call for waypoints, A* switching "
                 "targets", _waypoints, ADVISOR_OPTIONS | SENSING_OPTIONS | {"ranking"}, needs_advisor=True, steerable=True),
    PlannerEntry("llm-direct", "the pure-LLM baseline (the paper's Fig. 1): the LLM writes the whole path in "
                 "one reply, checked move by move and not repaired", _direct,
                 (ADVISOR_OPTIONS | SENSING_OPTIONS) - {"person"},
                 needs_advisor=True, walker=True),
    PlannerEntry("ppo", "the paper's PPO baseline: the greedy roll-out of --model MODEL.zip (or trained on the "
                 "fly)", _ppo, frozenset({"model", "ppo_episodes", "seed"}), walker=True, seeded=True),
)}
assert set(CLASSICAL) <= set(REGISTRY)


def move_askers() -> list[str]:
    return [e.name for e in REGISTRY.values() if e.asks_moves]


def planner_entry(name: str) -> PlannerEntry:
    """The entry for a name; unknown names get a 'did you mean' hint."""
    entry = REGISTRY.get(name)
    if entry is None:
        close = difflib.get_close_matches(name, list(REGISTRY), n=1)
        hint = f"did you mean '{close[0]}'?" if close else f"choose one of {', '.join(REGISTRY)}."
        raise InputError(f"unknown planner '{name}'; {hint}")
    return entry


def build_planner(name: str, options: PlannerOptions = PlannerOptions()) -> Planner:
    entry = planner_entry(name)
    if options.person is not None and not entry.steerable:
        steerable = ", ".join(e.name for e in REGISTRY.values() if e.steerable)
        raise InputError(f"{name} cannot be steered by a person; choose one of {steerable}.")
    if options.sensing is None:
        if options.prior is not None or options.sensing_model != "square" or options.replan_search != "backward":
            raise InputError("--prior, --sensing-model and --replan-search are for a robot that senses as it moves: "
                             "add --sensing R.")
        return entry.build(options)
    if "sensing" not in entry.options:
        raise InputError(f"{name} cannot plan with --sensing; it needs the whole map before it starts.")
    from llmastar.unknown.planner import SensingPlanner
    from llmastar.unknown.sensing import SensingModel

    return SensingPlanner(name, options, SensingModel(options.sensing, options.sensing_model))  # type: ignore[arg-type]


_OPTION_NAMES = frozenset(f.name for f in dataclasses.fields(PlannerOptions))


def get_planner(name: str, **options: Any) -> Planner:
    """Build any registered planner by name. Options are PlannerOptions fields; `llm` may be a spec string.
    An option the planner does not read is refused, so nothing is silently ignored."""
    entry = planner_entry(name)
    unknown = sorted(set(options) - _OPTION_NAMES)
    if unknown:
        raise InputError(f"get_planner takes no option '{unknown[0]}'; the options are "
                         f"{', '.join(sorted(_OPTION_NAMES))}.")
    unused = sorted(set(options) - entry.options)
    if unused:
        raise InputError(f"{name} does not use the option '{unused[0]}'"
                         + (f"; it reads {', '.join(sorted(entry.options))}." if entry.options else "."))
    if isinstance(options.get("llm"), str):
        options["llm"] = LlmSettings(spec=options["llm"])
    return build_planner(name, PlannerOptions(**options))
