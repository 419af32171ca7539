"""Every planner by name, with its capabilities as data: the one place that turns a PlanSpec into a
planner, and the only place that wires planners, advisors and replanners together.

    import llmastar
    planner = llmastar.get_planner("llm-astar", advisor="oracle")
    planner = llmastar.build_planner(llmastar.PlanSpec(planner="wastar", weight=3))
"""

from __future__ import annotations

import dataclasses
import difflib
import functools
from collections.abc import Callable
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np

from llmastar.advisors import advisor_factory, is_llm_advisor, seeded_advice, true_map_advisor
from llmastar.errors import InputError
from llmastar.plan_spec import PlanSpec, Robot, changed, flag
from llmastar.plugins import PlannerPlugin, build_plugin_planner, load_planner_plugins
from llmastar.search.jps import JPS_MOTION
from llmastar.search.motion import MotionModel
from llmastar.search.planners import CLASSICAL, PLANNER_HELP, Planner, classical_planner
from llmastar.search.problem import Problem

if TYPE_CHECKING:
    from llmastar.advice.advisor import AdvisorFactory
    from llmastar.advice.steering import Person
    from llmastar.planners.memory import PlannerMemory
    from llmastar.unknown.replanners import Replanner
    from llmastar.usage import LlmBudget


@dataclass(frozen=True)
class Attached:
    """What a plan is built with beyond its spec: live objects that no JSON carries."""

    #: An Advisor, or a function that makes one per problem; it replaces `spec.advisor`.
    advisor: Any = None
    #: A person reviewing every proposal (a session engine); the advisor is wrapped with Reviewed.
    person: Person | None = None
    #: Steer as sessions did before transcript version 5 (replaying one): see `advice/steering.Reviewed`.
    legacy_steering: bool = False
    #: The robot's prior belief as free cells; it replaces `spec.sensing.prior`.
    prior: np.ndarray | None = None
    #: A walk's memory, shared by the planners its replans build (set by the walk, not by callers).
    memory: PlannerMemory | None = None


def advisor_for(spec: PlanSpec, attached: Attached) -> AdvisorFactory:
    """The advisor the spec names (or the attached one), wrapped for the attached person if there is one:
    what every advised planner's builder consults, a plugin's included."""
    return advisor_factory(spec, attached.advisor, attached.person, attached.legacy_steering, attached.memory)


def any_motion(motion: MotionModel) -> bool:
    return True


@dataclass(frozen=True)
class PlannerEntry:
    name: str
    help: str
    build: Callable[[PlanSpec, Attached], Planner]
    #: The spec's leaves it reads (a prefix covers its leaves: "llm" reads every LLM setting). Every planner
    #: reads the motion model; `motions` says which it accepts.
    options: frozenset[str] = frozenset()
    needs_advisor: bool = False
    steerable: bool = False
    #: Walks without an open list; search complexity counts the cells it accessed.
    walker: bool = False
    #: Its result depends on `seed` (so benchmarks repeat it over seeds).
    seeded: bool = False
    #: Asks move questions (so `--move-advice` changes how it is advised).
    asks_moves: bool = False
    #: Knows the cells it will expand next, so `--llm-concurrency` can ask their move questions ahead.
    asks_ahead: bool = False
    #: Learns a policy before it plans (PPO): tables keep it in a group of its own.
    learned: bool = False
    motions: Callable[[MotionModel], bool] = any_motion
    #: The motion models `motions` accepts, in words (for the refusal).
    motion_note: str = "any motion model"
    #: With --sensing, how the robot replans (None: the planner itself, from scratch on the belief).
    replanner: Callable[[PlanSpec, Problem], Replanner] | None = None
    #: The package it came from: llmastar, or the distribution whose `llmastar.planners` entry point added it.
    origin: str = "llmastar"

    def reads(self, leaf: str) -> bool:
        """Whether it reads this leaf (or, for a field like 'sensing', any leaf under it)."""
        if leaf == "motion" or leaf.startswith("motion.") or leaf in FOOTPRINT_OPTIONS:
            return True
        return any(leaf == o or leaf.startswith(o + ".") or o.startswith(leaf + ".") for o in self.options)


ADVISOR_OPTIONS = frozenset({"advisor", "llm", "seed"})
#: Every planner but PPO can walk terrain it has not seen; only astar chooses how it replans.
SENSING_OPTIONS = frozenset({"sensing.radius", "sensing.model", "sensing.prior", "sensing.memory"})
#: What a steerable planner reads when a person steers it.
STEERING_OPTIONS = frozenset({"veto"})
#: Every planner plans for the robot's footprint (the map it is handed has the inflated cells blocked).
FOOTPRINT_OPTIONS = frozenset({"robot.radius"})
#: What the planners that honour a costmap read (the search kernels and the advised A* planners).
COST_OPTIONS = frozenset({"robot.inflation_radius", "robot.cost_scaling", "robot.cost_weight", "robot.costmap"})


def _llm_step(spec: PlanSpec, attached: Attached) -> Planner:
    from llmastar.planners.llm_step import LlmStepAStar

    return LlmStepAStar(advisor_for(spec, attached), ranking=spec.ranking, weight=spec.weight_or(1.0))


def _llm_greedy(spec: PlanSpec, attached: Attached) -> Planner:
    from llmastar.planners.llm_greedy import LlmGreedy

    return LlmGreedy(advisor_for(spec, attached), max_steps=spec.max_steps)


def _hierarchical(spec: PlanSpec, attached: Attached) -> Planner:
    from llmastar.planners.hierarchical import HierarchicalLlmAStar

    return HierarchicalLlmAStar(
        advisor_for(spec, attached),
        max_stages=spec.max_stages,
        env_value=spec.env_value,
        seed=spec.seed,
        ranking=spec.ranking,
        value_reward=spec.value_reward,
        value_terms=spec.value_terms,
        memory=attached.memory,
    )


def _waypoints(spec: PlanSpec, attached: Attached) -> Planner:
    from llmastar.planners.waypoints import LlmWaypoints

    return LlmWaypoints(advisor_for(spec, attached), ranking=spec.ranking)


def _direct(spec: PlanSpec, attached: Attached) -> Planner:
    from llmastar.planners.llm_direct import LlmDirect

    return LlmDirect(advisor_for(spec, attached))


def _ppo(spec: PlanSpec, attached: Attached) -> Planner:
    from llmastar.rl.planner import PpoPlanner

    if spec.model is not None and not spec.model.is_file():
        raise InputError(f"the PPO model {spec.model} does not exist; train one with `llmastar train-ppo`.")
    return PpoPlanner(spec.model, spec.ppo_episodes, spec.seed)


def _dstar_lite(spec: PlanSpec, attached: Attached) -> Planner:
    from llmastar.unknown.planner import DStarLitePlanner

    return DStarLitePlanner()


def _repeated_astar(spec: PlanSpec, problem: Problem) -> Replanner:
    from llmastar.unknown.replanners import RepeatedAStar

    assert spec.sensing is not None
    if spec.sensing.replan_search == "forward":
        return _planner_replanner(spec, problem, Attached())
    return RepeatedAStar(problem.motion, name="astar", costs=problem.multipliers)


def _dstar_replanner(spec: PlanSpec, problem: Problem) -> Replanner:
    from llmastar.unknown.replanners import DStarLite

    return DStarLite(problem.motion, costs=problem.multipliers)


def _classical(name: str, reads: frozenset[str], **capabilities: Any) -> PlannerEntry:
    kernel = reads & {"ranking", "weight"}
    reads = reads if name == "jps" else reads | COST_OPTIONS
    return PlannerEntry(
        name,
        PLANNER_HELP[name],
        lambda spec, _: classical_planner(
            name, **{k: getattr(spec, k) for k in kernel if getattr(spec, k) is not None}
        ),
        reads | SENSING_OPTIONS,
        **capabilities,
    )


REGISTRY: dict[str, PlannerEntry] = {
    entry.name: entry
    for entry in (
        _classical("astar", frozenset({"ranking", "sensing.replan_search"}), replanner=_repeated_astar),
        _classical("dijkstra", frozenset()),
        _classical("wastar", frozenset({"weight"})),
        _classical("gbfs", frozenset()),
        _classical(
            "jps",
            frozenset(),
            motions=lambda motion: motion == JPS_MOTION,
            motion_note="8-connected moves, octile costs and no corner cutting (MovingAI's rules)",
        ),
        PlannerEntry(
            "dstar-lite",
            "D* Lite (Koenig and Likhachev 2002): with --sensing it repairs its last search "
            "as the robot sees new cells; on a known map it is one backward search",
            _dstar_lite,
            SENSING_OPTIONS | COST_OPTIONS,
            replanner=_dstar_replanner,
        ),
        PlannerEntry(
            "llm-astar-step",
            "the paper's LLM A*: the advisor names the moves worth taking at each expanded cell",
            _llm_step,
            ADVISOR_OPTIONS | SENSING_OPTIONS | STEERING_OPTIONS | COST_OPTIONS | {"ranking", "weight"},
            needs_advisor=True,
            steerable=True,
            asks_moves=True,
            asks_ahead=True,
        ),
        PlannerEntry(
            "llm-astar",
            "the paper's hierarchical planner: advisor sub-goals, A* stages, jump points, learned value",
            _hierarchical,
            ADVISOR_OPTIONS
            | SENSING_OPTIONS
            | STEERING_OPTIONS
            | COST_OPTIONS
            | {"max_stages", "env_value", "value_reward", "value_terms", "ranking"},
            needs_advisor=True,
            steerable=True,
            seeded=True,
        ),
        PlannerEntry(
            "llm-greedy",
            "the paper's LLM Greedy: step to the proposed neighbour nearest the goal, no backtracking",
            _llm_greedy,
            ADVISOR_OPTIONS | SENSING_OPTIONS | STEERING_OPTIONS | {"max_steps"},
            needs_advisor=True,
            steerable=True,
            walker=True,
            asks_moves=True,
        ),
        PlannerEntry(
            "llm-waypoints",
            "Meng et al.'s LLM-A* (EMNLP 2024): one call for waypoints, A* switching targets",
            _waypoints,
            ADVISOR_OPTIONS | SENSING_OPTIONS | STEERING_OPTIONS | COST_OPTIONS | {"ranking"},
            needs_advisor=True,
            steerable=True,
        ),
        PlannerEntry(
            "llm-direct",
            "the pure-LLM baseline (the paper's Fig. 1): the LLM writes the whole path in "
            "one reply, checked move by move and not repaired",
            _direct,
            ADVISOR_OPTIONS | SENSING_OPTIONS,
            needs_advisor=True,
            walker=True,
        ),
        PlannerEntry(
            "ppo",
            "the paper's PPO baseline: the greedy roll-out of --model MODEL.zip (or trained on the fly)",
            _ppo,
            frozenset({"model", "ppo_episodes", "seed"}),
            walker=True,
            seeded=True,
            learned=True,
        ),
    )
}
assert set(CLASSICAL) <= set(REGISTRY)


def _plugin_entry(plugin: PlannerPlugin, origin: str) -> PlannerEntry:
    """A plugin as an entry: it plans on any motion model and on terrain it has not seen (rebuilt on the
    belief at each replan), and reads the advisor's options when it consults one."""
    reads = SENSING_OPTIONS | (ADVISOR_OPTIONS if plugin.needs_advisor else frozenset())
    return PlannerEntry(
        plugin.name,
        plugin.summary,
        lambda spec, attached: build_plugin_planner(plugin, origin, spec, attached),
        reads | ({"seed"} if plugin.seeded else frozenset()),
        needs_advisor=plugin.needs_advisor,
        seeded=plugin.seeded,
        walker=plugin.walker,
        origin=origin,
    )


@functools.cache
def _loaded() -> tuple[dict[str, PlannerEntry], dict[str, str]]:
    """The built-in planners and the plugins' (loaded once, on first use, so a plugin may import llmastar);
    and the sentence of each plugin that failed, by its entry point's name."""
    found = load_planner_plugins(REGISTRY)
    entries = dict(REGISTRY) | {plugin.name: _plugin_entry(plugin, origin) for plugin, origin in found.plugins}
    return entries, dict(found.failures)


def planners() -> dict[str, PlannerEntry]:
    """Every planner by name: the built-in ones in their tables' order, then the plugins'."""
    return _loaded()[0]


def plugin_failures() -> list[str]:
    """One sentence per planner plugin that could not be loaded (the others load all the same)."""
    return list(_loaded()[1].values())


def move_askers() -> list[str]:
    return [e.name for e in planners().values() if e.asks_moves]


def ahead_askers() -> list[str]:
    return [e.name for e in planners().values() if e.asks_ahead]


def steerable_planners() -> list[str]:
    return [e.name for e in planners().values() if e.steerable]


def planner_entry(name: str) -> PlannerEntry:
    """The entry for a name; unknown names get a 'did you mean' hint, and a plugin that failed to load its
    reason."""
    entry = planners().get(name)
    if entry is None:
        failed = _loaded()[1].get(name)
        if failed is not None:
            raise InputError(failed)
        close = difflib.get_close_matches(name, list(planners()), n=1)
        hint = f"did you mean '{close[0]}'?" if close else f"choose one of {', '.join(planners())}."
        raise InputError(f"unknown planner '{name}'; {hint}")
    return entry


def users(leaf: str) -> str:
    return ", ".join(e.name for e in planners().values() if leaf in e.options or e.reads(leaf)) or "no planner"


def check_spec(spec: PlanSpec, attached: Attached = Attached(), steered: bool = False) -> PlannerEntry:
    """The planner's entry, once the spec asks nothing of it that it would ignore or cannot do; else one
    sentence saying which option and why. `steered`: a person will review it (as `attached.person` does)."""
    entry = planner_entry(spec.planner)
    if (steered or attached.person is not None) and not entry.steerable:
        raise InputError(
            f"{entry.name} cannot be steered by a person; choose one of {', '.join(steerable_planners())}."
        )
    uses_llm = entry.needs_advisor and attached.advisor is None and is_llm_advisor(spec.advisor)
    for leaf in changed(spec):
        if leaf == "seed":
            if not (entry.seeded or (entry.needs_advisor and attached.advisor is None and seeded_advice(spec.advisor))):
                seeded = ", ".join(e.name for e in planners().values() if e.seeded)
                raise InputError(
                    f"--seed has no effect on {entry.name} with this advisor; it seeds the LLM's "
                    f"sampling, the noisy oracle and the seeded planners ({seeded})."
                )
        elif leaf == "veto":
            if not (steered or attached.person is not None):
                raise InputError("--veto is for a person in the loop: add --interactive (or attach a person).")
        elif leaf.startswith("llm."):
            if not uses_llm:
                reason = (
                    f"{entry.name} asks no LLM"
                    if not entry.reads("llm")
                    else f"the advisor is '{spec.advisor if attached.advisor is None else 'given'}'"
                )
                raise InputError(f"{flag(leaf)} has no effect here: {reason}.")
            if leaf == "llm.move_advice" and not entry.asks_moves:
                raise InputError(
                    f"--move-advice has no effect on {entry.name}; only {' and '.join(move_askers())} "
                    "ask move questions."
                )
            if leaf == "llm.concurrency":
                _check_concurrency(entry, steered or attached.person is not None)
        elif leaf in COST_OPTIONS and not entry.reads(leaf):
            raise InputError(
                f"{entry.name} assumes every move costs its length and takes no costmap ({flag(leaf)}); "
                f"the planners that take one are {users(leaf)}."
            )
        elif not entry.reads(leaf):
            raise InputError(f"{flag(leaf)} has no effect on {entry.name}; it is for {users(leaf)}.")
    if not entry.motions(spec.motion):
        others = ", ".join(e.name for e in planners().values() if e.motions is any_motion)
        raise InputError(
            f"{entry.name} plans only with {entry.motion_note}; for this motion model use one of {others}."
        )
    if attached.advisor is not None and not entry.needs_advisor:
        raise InputError(f"{entry.name} does not use the option 'advisor'; it consults no advisor.")
    if spec.ranking == "seed-reparent" and entry.name != "astar":
        raise InputError(f"--ranking seed-reparent is for astar; {entry.name} takes 'textbook' or 'seed'.")
    robot = spec.robot
    if robot.cost_scaling != Robot().cost_scaling and robot.inflation_radius is None:
        raise InputError("--cost-scaling shapes nav2's inflation costs: add --inflation-radius.")
    if robot.cost_weight != Robot().cost_weight and robot.inflation_radius is None and robot.costmap is None:
        raise InputError("--cost-weight scales a costmap's costs: add --costmap or --inflation-radius.")
    _check_value_options(spec, entry)
    if spec.sensing is not None and entry.replanner is _repeated_astar and spec.ranking != "textbook":
        raise InputError("--ranking seed has no effect with --sensing: the robot replans with textbook A*.")
    return entry


def _check_concurrency(entry: PlannerEntry, steered: bool) -> None:
    """Questions are asked ahead only where the search knows its next cells and nobody reviews them."""
    if not entry.asks_ahead:
        raise InputError(
            f"--llm-concurrency has no effect on {entry.name}: each of its questions waits on the answer "
            f"before it; only {' and '.join(ahead_askers())} knows its next questions ahead."
        )
    if steered:
        raise InputError(
            "--llm-concurrency asks questions before their cell is reached, and a person reviews each "
            "one as it comes: leave it at 1 with a person in the loop."
        )


def _check_value_options(spec: PlanSpec, entry: PlannerEntry) -> None:
    """The environment value's two readings need a value, and the belief reward a robot that senses."""
    if not entry.reads("value_reward"):
        return
    asked = [flag(leaf) for leaf in ("value_reward", "value_terms") if leaf in changed(spec)]
    if asked and spec.env_value == "off":
        verb = "shapes" if len(asked) == 1 else "shape"
        raise InputError(f"{' and '.join(asked)} {verb} the environment value: add --env-value bonus or cost.")
    if spec.value_reward == "belief" and spec.sensing is None:
        raise InputError(
            "--value-reward belief rewards what the robot's belief changed as it sensed: add --sensing R "
            "(on a known map nothing changes)."
        )
    if spec.value_terms == "g+h" and spec.ranking != "textbook":
        raise InputError(
            "--value-terms g+h shapes textbook A*'s h; the seed ranking adds the value to its key already."
        )


def fit_spec(planner: str, **values: Any) -> PlanSpec:
    """The spec for `planner` with each value set where the planner reads it: a suite's advisor, LLM, seed
    and PPO budget apply to the rows that use them and leave the others at their defaults."""
    entry = planner_entry(planner)
    advisor = values.get("advisor", "llm") if entry.needs_advisor else "llm"
    uses_llm = entry.needs_advisor and is_llm_advisor(advisor)
    seeded = entry.seeded or (entry.needs_advisor and seeded_advice(advisor))
    kept = {
        name: value
        for name, value in values.items()
        if (name == "llm" and uses_llm)
        or (name == "seed" and seeded)
        or (name == "advisor" and entry.needs_advisor)
        or (name not in ("llm", "seed", "advisor") and entry.reads(name))
    }
    spec = PlanSpec(planner=planner, **kept)
    if not entry.asks_ahead and spec.llm.concurrency != 1:  # the suite's rows that ask ahead take it
        spec = spec.replace(llm=dataclasses.replace(spec.llm, concurrency=1))
    return spec


def build_planner(spec: PlanSpec, attached: Attached = Attached()) -> Planner:
    """The planner a spec describes, checked first (see check_spec). With sensing, the robot walks and
    replans: with the entry's own replanner, or with the planner built anew on the belief each time."""
    entry = check_spec(spec, attached)
    if spec.sensing is None:
        return entry.build(spec, attached)
    from llmastar.unknown.planner import SensingPlanner
    from llmastar.unknown.sensing import SensingModel

    if entry.replanner is None:  # built once now, so a bad option is refused before the robot moves
        entry.build(spec.replace(sensing=None), dataclasses.replace(attached, prior=None))
    own = entry.replanner

    def replanner(truth: Problem, memory: PlannerMemory) -> Replanner:
        if own is not None:
            return own(spec, truth)
        return _planner_replanner(spec, truth, dataclasses.replace(attached, memory=memory))

    prior = attached.prior if attached.prior is not None else spec.sensing.prior
    watcher = attached.person.observe if attached.person is not None else None
    sensing = SensingModel(spec.sensing.radius, spec.sensing.model)
    return SensingPlanner(entry.name, replanner, sensing, prior, watcher, spec.sensing.memory)


def _planner_replanner(spec: PlanSpec, truth: Problem, attached: Attached) -> Replanner:
    """The planner, built anew for each replan with what the walk's LLM budget has left; an oracle advisor
    answers from the true map."""
    from llmastar.unknown.replanners import PlannerReplanner

    plain = spec.replace(sensing=None)
    entry = planner_entry(spec.planner)
    advisor = attached.advisor if attached.advisor is not None else true_map_advisor(spec, truth)
    inner = dataclasses.replace(attached, advisor=advisor, prior=None)

    def build(remaining: LlmBudget) -> Planner:
        return entry.build(plain.replace(llm=dataclasses.replace(plain.llm, budget=remaining)), inner)

    return PlannerReplanner(build, truth.motion, entry.name, spec.llm.budget, costmap=truth.costmap)
