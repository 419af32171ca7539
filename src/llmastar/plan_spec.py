"""`PlanSpec`: the one description of a plan, typed, frozen and JSON round-trippable, with a version: the
planner's name, its own options (checked by the planner's entry, `llmastar.catalog`), and the shared parts
(motion model, robot, sensing, LLM settings, advisor, veto, seed).

The command line, sessions and their transcripts, the page's form and bench jobs all build one and hand it
to the registry, which checks it against the planner's entry and builds the planner. So what a user set is
never lost between a front end, a transcript and a replay. Two rules live here and nowhere else: the
authors' ranking turns corner cutting on (their code let diagonals cut corners), and the plan's seed is
the LLM's seed.

An option is a *leaf*: a dotted path into the spec's shared parts (`motion.connectivity`,
`llm.budget.max_calls`) or the name of a planner's own option (`weight`). `OPTIONS` gives each shared leaf
its flag and help; a planner's options carry their own help.
"""

from __future__ import annotations

import dataclasses
import json
import types
import typing
from pathlib import Path
from typing import Annotated, Any, Literal, get_args

from pydantic import ConfigDict, Field, TypeAdapter, ValidationError
from pydantic.dataclasses import dataclass
from pydantic_core import to_jsonable_python

from llmastar.advice.steering import VetoRule
from llmastar.errors import InputError
from llmastar.grid.core import Cell, Grid, cell_text
from llmastar.grid.costmap import length_text, robot_map
from llmastar.llm.spec import SPEC_HELP, LlmSettings
from llmastar.search.motion import MotionModel
from llmastar.search.problem import Problem

SPEC_VERSION = 2
SensingKind = Literal["square", "sight"]
ReplanSearch = Literal["backward", "forward"]
STRICT = ConfigDict(extra="forbid")


@dataclass(frozen=True, config=STRICT)
class Sensing:
    """Terrain the robot has not seen: it senses within `radius` cells as it moves, and replans."""

    radius: Annotated[int, Field(ge=1)]
    model: SensingKind = "square"
    #: What the robot believed before it started: a map file, or 'stale:SEED' (the true map with seeded
    #: patches cleared or filled, as the `unknown` benchmark uses). None: unseen cells are believed free.
    prior: str | None = None
    #: astar only: 'backward' (from the goal, the walk D* Lite makes) or 'forward' (textbook A* from the robot).
    replan_search: ReplanSearch = "backward"
    #: A robot memory file (unknown/memory_file.py): read before the walk when it exists, written after it.
    memory: Path | None = None


@dataclass(frozen=True, config=STRICT)
class Robot:
    """The robot's size and what moving costs it (grid/costmap.py). Lengths are in the map's unit: metres
    for a map with a resolution (ROS yaml), else cells. The defaults are a point robot on uniform costs."""

    radius: Annotated[float, Field(ge=0.0)] = 0.0
    #: Costs from the map by nav2's inflation rule, out to this distance from obstacles.
    inflation_radius: Annotated[float, Field(ge=0.0)] | None = None
    #: nav2's cost_scaling_factor: how fast the inflation cost falls with distance (per unit of length).
    cost_scaling: Annotated[float, Field(gt=0.0)] = 3.0
    #: nav2 Smac's cost_travel_multiplier: a move costs length * (1 + weight * cost / 252).
    cost_weight: Annotated[float, Field(ge=0.0)] = 2.0
    #: A costmap image whose gray values are nav2 costs (254 lethal, 255 unknown), the map's size.
    costmap: Path | None = None

    @property
    def is_point(self) -> bool:
        return self == Robot()


#: A version 1 spec's planner options, written flat beside the shared parts, and their defaults then.
V1_OPTIONS: dict[str, Any] = {
    "ranking": "textbook",
    "weight": None,
    "max_stages": 8,
    "env_value": "off",
    "value_reward": "static",
    "value_terms": "g",
    "max_steps": None,
    "model": None,
    "ppo_episodes": 2000,
}


@dataclass(frozen=True, config=STRICT)
class PlanSpec:
    planner: str = "astar"
    #: The planner's own options by name (JSON values; the planner's entry validates them): only what was set,
    #: so every other option is at the planner's default.
    options: dict[str, Any] = Field(default_factory=dict)
    #: 'llm' (the model in `llm`), 'oracle', 'noisy-oracle:P', 'person', or an LLM spec (embedded, openai:M).
    advisor: str = "llm"
    seed: int = 0
    motion: MotionModel = MotionModel()
    sensing: Sensing | None = None
    llm: LlmSettings = LlmSettings()
    #: With a person in the loop: 'soft' (a declined proposal is held back; the plan stays complete) or
    #: 'binding' (never taken again; the plan may end with no path under the person's vetoes).
    veto: VetoRule = "soft"
    robot: Robot = Robot()

    def __post_init__(self) -> None:
        options = {k: v for k, v in to_jsonable_python(self.options).items() if v is not None}
        object.__setattr__(self, "options", options)
        if str(options.get("ranking", "")).startswith("seed") and not self.motion.corner_cutting:
            object.__setattr__(self, "motion", dataclasses.replace(self.motion, corner_cutting=True))
        if self.llm.seed != self.seed:
            object.__setattr__(self, "llm", dataclasses.replace(self.llm, seed=self.seed))

    @staticmethod
    def of(planner: str, **values: Any) -> PlanSpec:
        """A spec from keywords: the shared parts by their names, anything else a planner option
        (`PlanSpec.of("wastar", weight=3)`)."""
        shared = {k: v for k, v in values.items() if k in SHARED_FIELDS}
        options = {k: v for k, v in values.items() if k not in SHARED_FIELDS}
        return PlanSpec(planner=planner, options=options, **shared)

    def __hash__(self) -> int:
        return hash(json.dumps(self.to_json(), sort_keys=True))

    def problem(self, grid: Grid, start: Cell, goal: Cell) -> Problem:
        """The query under this spec's motion model and robot: the one way a front end makes a Problem to
        plan. A start or goal that the robot's footprint cannot stand on is refused in one sentence."""
        if self.robot.is_point:
            return Problem(grid, start, goal, self.motion)
        robot = self.robot
        if robot.costmap is not None and robot.inflation_radius is not None:
            raise InputError("--costmap and --inflation-radius both give costs; choose one.")
        made = robot_map(
            grid, robot.radius, robot.inflation_radius, robot.cost_scaling, robot.cost_weight, robot.costmap
        )
        for name, cell in (("start", start), ("goal", goal)):
            if grid.is_free(cell) and not made.grid.is_free(cell):
                unit = made.costmap.unit
                away = length_text(round(float(made.costmap.clearance[cell]), 2), unit)
                raise InputError(
                    f"the {name} {cell_text(cell)} is {away} from the nearest obstacle, within the robot's radius "
                    f"of {length_text(robot.radius, unit)}: the robot cannot stand there."
                )
        return Problem(made.grid, start, goal, self.motion, made.costmap)

    def replace(self, **changes: Any) -> PlanSpec:
        """A copy with some fields changed, validated again."""
        return dataclasses.replace(self, **changes)

    def to_json(self) -> dict[str, Any]:
        data = _ADAPTER.dump_python(self, mode="json")
        del data["llm"]["seed"]  # the plan's seed, written once
        return {"version": SPEC_VERSION, **data}

    @staticmethod
    def from_json(data: object) -> PlanSpec:
        """A spec from its JSON form (version 1's flat options are read too); a wrong version or a bad value
        is one sentence (InputError)."""
        if not isinstance(data, dict):
            raise InputError("a plan spec must be a JSON object.")
        version = data.get("version")
        if version not in (1, SPEC_VERSION):
            raise InputError(f"this plan spec has version {version!r}; this llmastar reads versions 1 and 2.")
        fields = {k: v for k, v in data.items() if k != "version"}
        if version == 1:
            flat = {k: fields.pop(k) for k in V1_OPTIONS if k in fields}
            fields["options"] = {k: v for k, v in flat.items() if v != V1_OPTIONS[k]}
        return validated(lambda: _ADAPTER.validate_python(fields))


_ADAPTER: TypeAdapter[PlanSpec] = TypeAdapter(PlanSpec)
#: The spec's shared parts by name: a keyword or top-level leaf not among them is a planner option.
SHARED_FIELDS = frozenset(f.name for f in dataclasses.fields(PlanSpec)) - {"options"}


@dataclasses.dataclass(frozen=True)
class Option:
    flag: str
    help: str


#: Every leaf the command line exposes, with its flag and help. `planner` and the LLM's leaves are shown
#: by their own commands' options; a leaf not named here has the flag `--name-with-dashes`.
OPTIONS: dict[str, Option] = {
    "advisor": Option(
        "--advisor",
        "For llm-* planners: 'llm', 'oracle' (answers from the true optimal path: an "
        "upper bound, not an LLM), 'noisy-oracle:P' (the oracle's answer with probability P, else a "
        "random one; seeded by --seed), or 'person' (with --interactive: you answer every question).",
    ),
    "motion.connectivity": Option("--connectivity", "8 or 4 neighbours."),
    "motion.corner_cutting": Option("--corner-cutting", "Let a diagonal pass a blocked corner."),
    "motion.cost": Option("--cost", "'octile' (diagonal sqrt 2) or 'manhattan' (diagonal 2)."),
    "sensing.radius": Option(
        "--sensing",
        "Terrain not seen yet: the robot knows only the cells within this radius "
        "of where it has been, moves and replans.",
    ),
    "sensing.model": Option(
        "--sensing-model",
        "With --sensing: 'square' (every cell within the radius) or 'sight' (within it and in line of sight).",
    ),
    "sensing.prior": Option(
        "--prior",
        "With --sensing: a map of what the robot believed before it started (may "
        "be wrong); without it unseen cells are believed free.",
    ),
    "sensing.memory": Option(
        "--memory",
        "With --sensing: a robot memory file. Read before the walk when it exists (what earlier walks on this "
        "map saw, their key points and learned value), written after it.",
    ),
    "sensing.replan_search": Option(
        "--replan-search",
        "For astar with --sensing: 'backward' (from the goal, the "
        "walk D* Lite makes) or 'forward' (textbook A* from the robot).",
    ),
    "seed": Option("--seed", "Seed for the LLM's sampling and any other randomness."),
    "robot.radius": Option(
        "--robot-radius",
        "The robot's radius (metres on a map with a resolution, such as ROS yaml; else cells): cells this "
        "close to an obstacle are blocked for every planner.",
    ),
    "robot.inflation_radius": Option(
        "--inflation-radius",
        "Traversal costs from the map by nav2's inflation rule, falling from 252 at the robot's radius to 0 at "
        "this distance from obstacles (same unit as --robot-radius).",
    ),
    "robot.cost_scaling": Option(
        "--cost-scaling", "With --inflation-radius: nav2's cost_scaling_factor, how fast the cost falls (per unit)."
    ),
    "robot.cost_weight": Option(
        "--cost-weight",
        "With a costmap: a move costs its length x (1 + weight x cost / 252), cost the mean over its two cells "
        "(nav2 Smac's cost_travel_multiplier).",
    ),
    "robot.costmap": Option(
        "--costmap",
        "A costmap image of the map's size whose gray values are nav2 costs: 0 free, 1-253 a cost, 254 lethal, "
        "255 unknown (blocked).",
    ),
    "veto": Option(
        "--veto",
        "With a person in the loop: 'soft' (a declined move is held back and taken only when nothing "
        "else is left; after 5 declined sub-goals the goal is taken) or 'binding' (a declined move, "
        "sub-goal or waypoint is never taken again, so the plan may end with no path).",
    ),
    "llm.rules": Option(
        "--rules",
        "Your own rules for the LLM, added to the set-up it is told at the start (the system prompt), "
        "e.g. 'stay two cells from the walls'.",
    ),
    "llm.spec": Option("--llm", SPEC_HELP),
    "llm.base_url": Option(
        "--llm-base-url", "Server URL for openai:MODEL, e.g. http://127.0.0.1:11434/v1 (else OPENAI_BASE_URL)."
    ),
    "llm.temperature": Option("--llm-temperature", "Sampling temperature, 0 to 2."),
    "llm.timeout_s": Option("--llm-timeout", "Seconds to wait for one reply."),
    "llm.cache": Option(
        "--llm-cache", "Record every request and reply in this JSON-lines file, and answer repeats from it."
    ),
    "llm.replay": Option("--llm-replay", "Answer only from --llm-cache; a miss is an error."),
    "llm.budget.max_calls": Option("--max-llm-calls", "LLM calls allowed per plan."),
    "llm.budget.max_tokens": Option("--max-llm-tokens", "LLM tokens allowed per plan."),
    "llm.budget.max_seconds": Option("--max-llm-seconds", "Seconds of LLM replies allowed per plan."),
    "llm.obstacles": Option("--obstacles", "How the prompt describes obstacles: auto, rectangles, grid or coarse."),
    "llm.history": Option(
        "--llm-history",
        "'reset' (initial messages only, each step: the paper's choice) or 'window:N' (also the last N exchanges).",
    ),
    "llm.concurrency": Option(
        "--llm-concurrency",
        "llm-astar-step against a server: move questions in flight at once, the next open cells' asked ahead "
        "(1: none). The search and its result are those of 1; questions asked and never used are reported.",
    ),
    "llm.move_advice": Option(
        "--move-advice",
        "How move questions are asked: 'list' (the model writes a JSON list "
        "of moves) or 'scores' (the moves as lettered options, their probabilities read in "
        "one forward pass; 'list' where the backend gives no log-probabilities).",
    ),
}
#: Leaves a user never sets: derived from others (the LLM's seed is the plan's).
DERIVED = frozenset({"llm.seed"})
#: The sensing leaves when there is no sensing, so "changed" means the same for every leaf.
NO_SENSING = {
    "sensing.radius": None,
    "sensing.model": "square",
    "sensing.prior": None,
    "sensing.replan_search": "backward",
    "sensing.memory": None,
}


def flag(leaf: str) -> str:
    option = OPTIONS.get(leaf)
    return option.flag if option else "--" + leaf.rsplit(".", 1)[-1].replace("_", "-")


def leaves(spec: PlanSpec) -> dict[str, Any]:
    """Every option as a leaf, values as Python objects (a Path stays a Path): the shared parts' leaves and
    the planner options that were set."""
    flat: dict[str, Any] = {}

    def walk(prefix: str, value: Any) -> None:
        if dataclasses.is_dataclass(value) and not isinstance(value, type):
            for f in dataclasses.fields(value):
                walk(f"{prefix}{f.name}.", getattr(value, f.name))
        else:
            flat[prefix[:-1]] = value

    walk("", spec)
    del flat["options"]
    if spec.sensing is None:
        del flat["sensing"]
        flat.update(NO_SENSING)
    for leaf in DERIVED:
        flat.pop(leaf, None)
    return {**flat, **spec.options}


def spec_from_leaves(flat: dict[str, Any]) -> PlanSpec:
    """The spec whose leaves these are (missing ones at their defaults; a top-level leaf that is no shared
    part is a planner option, None meaning the planner's default), validated in one sentence."""
    nested: dict[str, Any] = {"options": {}}
    for leaf, value in flat.items():
        *parents, last = leaf.split(".")
        if not parents and last not in SHARED_FIELDS:
            nested["options"][last] = value
            continue
        node = nested
        for part in parents:
            node = node.setdefault(part, {})
        node[last] = value
    sensing = nested.pop("sensing", None)
    if sensing is not None and sensing.get("radius") is not None:
        nested["sensing"] = sensing
    elif sensing is not None:
        given = [flag(f"sensing.{k}") for k, v in sensing.items() if k != "radius" and v != NO_SENSING[f"sensing.{k}"]]
        if given:
            raise InputError(
                f"{', '.join(given)} {'is' if len(given) == 1 else 'are'} for a robot that senses as it "
                "moves: add --sensing R."
            )
    return validated(lambda: _ADAPTER.validate_python(nested))


def changed(spec: PlanSpec) -> list[str]:
    """The leaves set to something other than their default (every planner option that was set)."""
    default = leaves(PlanSpec(planner=spec.planner))
    return [leaf for leaf, value in leaves(spec).items() if leaf in spec.options or value != default.get(leaf)]


def validated(make: Any, prefix: str = "") -> Any:
    """Run a pydantic validation; its first error becomes one sentence naming the option's flag (`prefix`
    places the validated object's fields among the spec's leaves, as 'llm.' does for LlmSettings)."""
    try:
        return make()
    except ValidationError as error:
        first = error.errors()[0]
        where = prefix + ".".join(str(part) for part in first["loc"] if not isinstance(part, int))
        raise InputError(_sentence(flag(where) if where else "the plan spec", first)) from None


#: The longest given value a refusal repeats.
MAX_ECHO = 60


def _sentence(name: str, error: Any) -> str:
    """One sentence for a pydantic error: what the option must be, and what it was given."""
    value, ctx = error.get("input"), error.get("ctx") or {}
    shown = repr(value)
    shown = shown if len(shown) <= MAX_ECHO else shown[: MAX_ECHO - 4] + "...'"  # a sentence, not a paste
    given = f", not {shown}" if not isinstance(value, dict | list) else ""
    wants = {
        "literal_error": f"must be {ctx.get('expected')}",
        "greater_than_equal": f"must be at least {ctx.get('ge')}",
        "greater_than": f"must be more than {ctx.get('gt')}",
        "int_parsing": "must be a whole number",
        "int_from_float": "must be a whole number",
        "float_parsing": "must be a number",
        "bool_parsing": "must be true or false",
        "extra_forbidden": "is not an option",
        "unexpected_keyword_argument": "is not an option",
        "missing": "is needed",
    }.get(error["type"])
    if error["type"] in ("extra_forbidden", "unexpected_keyword_argument", "missing"):
        return f"{name} {wants}."
    return f"{name} {wants}{given}." if wants else f"{name}: {str(error['msg']).lower()}{given}."


def literal_choices(annotation: Any) -> tuple[Any, ...]:
    """The allowed values of a Literal type (empty for any other type)."""
    return get_args(annotation) if getattr(annotation, "__origin__", None) is Literal else ()


@dataclasses.dataclass(frozen=True)
class LeafType:
    """What values a leaf takes: its base type, the allowed values of a Literal, and whether None is allowed."""

    base: type
    choices: tuple[Any, ...] = ()
    optional: bool = False


def leaf_type(leaf: str) -> LeafType:
    """What a shared leaf takes (a planner option's type is in its entry's options model)."""
    owner: Any = {"motion": MotionModel, "sensing": Sensing, "llm": LlmSettings, "robot": Robot}.get(
        leaf.split(".")[0], PlanSpec
    )
    for part in leaf.split(".")[1:-1]:  # llm.budget.max_calls
        owner = typing.get_type_hints(owner)[part]
    annotation = (
        typing.get_type_hints(owner)[leaf.rsplit(".", 1)[-1]] if "." in leaf else typing.get_type_hints(PlanSpec)[leaf]
    )
    optional = NO_SENSING.get(leaf, "") is None
    if typing.get_origin(annotation) in (typing.Union, types.UnionType):
        args = [a for a in typing.get_args(annotation) if a is not type(None)]
        annotation, optional = args[0], True
    choices = literal_choices(annotation)
    return LeafType(type(choices[0]) if choices else annotation, choices, optional)


#: Leaves that name a file on the disk of the machine that plans (the memory file is also written).
FILE_LEAVES = ("sensing.prior", "sensing.memory", "robot.costmap", "model", "llm.cache")


def server_files(spec: PlanSpec) -> list[str]:
    """The flags of the file-naming leaves this spec sets (a stale prior names no file): what a spec that
    came from elsewhere, such as a transcript a page uploads, may not make a server read or write."""
    values = leaves(spec)
    return [
        flag(leaf)
        for leaf in FILE_LEAVES
        if values.get(leaf) is not None and not str(values[leaf]).startswith("stale:")
    ]
