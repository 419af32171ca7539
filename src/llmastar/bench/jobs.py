"""A benchmark job: one (suite, map, query, planner, seed, LLM). Jobs are values with a stable key, so
a results file can say which are done."""

from __future__ import annotations

import hashlib
import json
from dataclasses import asdict, dataclass, field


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
    adaptive_value: bool = True
    ppo_episodes: int = 2000
    #: The known optimal cost (MovingAI scen files carry it), for cost relative to optimal.
    optimum: float | None = None
    llm: dict = field(default_factory=dict, compare=False, hash=False)

    @property
    def uses_llm(self) -> bool:
        return self.planner.startswith("llm-") and self.advisor == "llm"

    def key(self) -> str:
        """What identifies a job in a results file; the LLM's identity is part of it when used."""
        fields = asdict(self)
        fields["llm"] = {k: fields["llm"].get(k) for k in ("spec", "base_url", "temperature")} if self.uses_llm else {}
        return hashlib.sha1(json.dumps(fields, sort_keys=True, default=str).encode()).hexdigest()[:16]
