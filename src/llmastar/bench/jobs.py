"""A benchmark job: one (suite, map, query, planner, seed, LLM). Jobs are values with a stable key, so
a results file can say which are done."""

from __future__ import annotations

import hashlib
import json
from dataclasses import asdict, dataclass, field

from llmastar.planners.env_value import DEFAULT_ENV_VALUE


UNSEEN_DEFAULTS = {"sensing": None, "sensing_model": "square", "prior": "", "replan_search": "backward"}
LLM_OPTIONS_IN_KEY = ("max_calls", "max_tokens", "max_seconds", "obstacles", "history", "move_advice")
#: An option at one of these values is left out of the key, so results files older than it keep theirs.
DEFAULT_VALUES = (None, "auto", 0, "list")


@dataclass(frozen=True)
class Job:
    suite: str
    #: A built-in map name, "file:PATH", "meng:SEED:INDEX" or "scale:NAME:FACTOR" (see bench.maps).
    map: str
    #: The row label tables group by, e.g. "llm-astar-step [oracle]".
    row: str
    planner: str
    start: tuple[int, int] | None = None
    goal: tuple[int, int] | None = None
    query: int = 0
    seed: int = 0
    advisor: str = "llm"
    ranking: str = "textbook"
    corner_cutting: bool = False
    env_value: str = DEFAULT_ENV_VALUE
    ppo_episodes: int = 2000
    #: Unseen terrain (the `unknown` suite): sensing radius and model, and the prior ("" none, "stale:SEED").
    sensing: int | None = None
    sensing_model: str = "square"
    prior: str = ""
    replan_search: str = "backward"
    #: The known optimal cost (MovingAI scen files carry it), for cost relative to optimal.
    optimum: float | None = None
    llm: dict = field(default_factory=dict, compare=False, hash=False)

    @property
    def uses_llm(self) -> bool:
        from llmastar.registry import planner_entry

        return planner_entry(self.planner).needs_advisor and self.advisor == "llm"

    def key(self) -> str:
        """What identifies a job in a results file; the LLM's identity is part of it when used (and any
        budget or prompt option that is not the default, so older results files keep their keys)."""
        fields = asdict(self)
        for name, default in UNSEEN_DEFAULTS.items():
            if fields[name] == default:
                del fields[name]  # jobs of the other suites keep the keys they had before these fields
        if self.uses_llm:
            keyed = {k: self.llm.get(k) for k in ("spec", "base_url", "temperature")}
            keyed.update({k: self.llm[k] for k in LLM_OPTIONS_IN_KEY if self.llm.get(k) not in DEFAULT_VALUES})
            fields["llm"] = keyed
        else:
            fields["llm"] = {}
        return hashlib.sha1(json.dumps(fields, sort_keys=True, default=str).encode()).hexdigest()[:16]
