"""The `paper` suite: the nine paper maps, every planner row, Table I and its ablation over sizes."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

from llmastar.bench.jobs import Job
from llmastar.bench.paper_numbers import TABLE_I
from llmastar.bench.tables import size_table
from llmastar.grid.builtin import PAPER_MAPS
from llmastar.planners.env_value import DEFAULT_ENV_VALUE


@dataclass(frozen=True)
class RowSpec:
    label: str
    planner: str
    advisor: str = "llm"
    ranking: str = "textbook"
    corner_cutting: bool = False
    env_value: str = DEFAULT_ENV_VALUE
    #: Rows that vary with the seed run --runs times; deterministic ones run once.
    repeats: bool = False
    #: Rows too slow for --quick (hundreds of LLM questions a map), run only in the full suite.
    slow: bool = False

    @property
    def group(self) -> str:
        from llmastar.registry import planner_entry

        if self.planner == "ppo":
            return "ppo"
        if planner_entry(self.planner).needs_advisor:
            return "oracle" if self.advisor == "oracle" else "llm"
        return "classical"


CLASSICAL = [
    RowSpec("A* (textbook)", "astar"),
    RowSpec("A* (authors' ranking)", "astar", ranking="seed", corner_cutting=True),
    RowSpec("weighted A* (w = 2)", "wastar"),
    RowSpec("greedy best-first", "gbfs"),
]
LLM_ROWS = [
    RowSpec("llm-astar-step", "llm-astar-step", repeats=True),
    RowSpec("llm-astar-step (authors' ranking)", "llm-astar-step", ranking="seed", corner_cutting=True, repeats=True,
            slow=True),
    RowSpec("llm-astar", "llm-astar", repeats=True),
    RowSpec("llm-astar (environment value: bonus)", "llm-astar", env_value="bonus", repeats=True),
    RowSpec("llm-greedy", "llm-greedy", repeats=True),
    RowSpec("llm-waypoints (Meng et al.)", "llm-waypoints", repeats=True),
    RowSpec("llm-direct (Fig. 1)", "llm-direct", repeats=True),
]
ORACLE_ROWS = [RowSpec(f"{r.label} [oracle bound]", r.planner, advisor="oracle", ranking=r.ranking,
                       corner_cutting=r.corner_cutting, env_value=r.env_value) for r in LLM_ROWS]
PPO_ROW = RowSpec("PPO", "ppo", repeats=True)
ROWS = [*CLASSICAL, *LLM_ROWS, PPO_ROW, *ORACLE_ROWS]
SIZES = (24, 16, 32)
GROUPS = ("classical", "llm", "oracle", "ppo")


def paper_jobs(runs: int, llm: dict, ppo_episodes: int, llm_maps: Sequence[str] | None = None,
               ppo_maps: Sequence[str] | None = None, groups: Sequence[str] = GROUPS,
               skip_slow: bool = False) -> list[Job]:
    jobs = []
    for name in PAPER_MAPS:
        for spec in ROWS:
            if spec.group not in groups or (skip_slow and spec.slow):
                continue
            if spec.group == "llm" and llm_maps is not None and name not in llm_maps:
                continue
            if spec.planner == "ppo" and ppo_maps is not None and name not in ppo_maps:
                continue
            for seed in range(runs if spec.repeats else 1):
                jobs.append(Job(suite="paper", map=name, row=spec.label, planner=spec.planner, seed=seed,
                                advisor=spec.advisor, ranking=spec.ranking, corner_cutting=spec.corner_cutting,
                                env_value=spec.env_value, ppo_episodes=ppo_episodes, llm=llm))
    return jobs


PAPER_DIFFERENCES = [
    "A* (authors' ranking) is their code's ranking, |h(start) - h(n)| + h(n): a breadth-first search, which is "
    "why it reproduces their A* row; textbook A* searches far fewer cells.",
    "Their LLM A* and LLM Greedy used GPT-3.5 (2024); ours use the LLM named in summary.json, so the LLM rows "
    "measure that model, not theirs.",
    "Their PPO trained 2,000 episodes from random free cells; ours uses the curriculum and the episode budget "
    "in summary.json. Their PPO search complexity (471 / 156 / 214) equals the free cells covered in training; "
    "ours is the roll-out's cells, with the training coverage in its own table.",
    "llm-astar's search complexity is the union of its stages' cells; the sum over stages is beside it.",
    "llm-astar-step (authors' ranking) is the like-for-like row to their LLM A*: their ranking (and corner "
    "cutting) in the search the adviser prunes; --quick leaves out its LLM row (it asks about 350 questions a "
    "map) but keeps its oracle bound.",
    "llm-direct is the paper's Fig. 1 baseline: the LLM writes the whole path and nothing is searched; a path "
    "with an invalid move or short of the goal counts as not found (invalid_path), and its search complexity is "
    "the cells of its valid beginning.",
    "llm-astar's environment value is off by default (it did not help in our ablation, BENCHMARKS.md); the "
    "'environment value: bonus' row is the paper's value with the pixel change as a bonus.",
    "Their MDT of 1 on Aisle comes from their tie-breaking; path length counts cells, start and goal included, "
    "in both.",
]


#: (extras key, what it counts) for the numbers shown beside a row's search complexity.
COMPARABLE = {"ppo": ("training_cells_visited", "cells visited in training (what the paper's PPO column counts)"),
              "llm-astar": ("search_summed_over_stages", "open + closed summed over the stages (cells searched "
                                                         "again in a later stage count again)")}


def comparable_table(rows: Sequence[dict], maps: Sequence[str]) -> list[str]:
    """Beside PPO's and llm-astar's search complexity, the number that differs from it in kind."""
    import json
    import statistics

    from llmastar.bench.tables import group, number

    groups = group(rows)
    lines = ["| row | counted | " + " | ".join(maps) + " |",
             "|---|---|" + "---|" * len(maps)]
    for spec in ROWS:
        if spec.planner not in COMPARABLE:
            continue
        key, meaning = COMPARABLE[spec.planner]
        cells = []
        for name in maps:
            members = groups.get((spec.label, name), [])
            values = [number(json.loads(r.get("extras") or "{}").get(key)) for r in members]
            found = [v for v in values if v is not None]
            cells.append(f"{statistics.fmean(found):g}" if found else "-")
        if any(c != "-" for c in cells):
            lines.append(f"| {spec.label} | {meaning} | " + " | ".join(cells) + " |")
    return lines if len(lines) > 2 else []


def map_table(rows: Sequence[dict], name: str) -> str:
    """One map's rows, printed while the suite runs."""
    return size_table(rows, [name], [r.label for r in ROWS])


def paper_tables(rows: list[dict]) -> str:
    labels = [r.label for r in ROWS]
    parts = []
    for size in SIZES:
        maps = [m for m in PAPER_MAPS if m.endswith(f"-{size}")]
        title = "Table I" if size == 24 else "ablation (Fig. 4)"
        parts.append(f"### {size}x{size} maps, {title}: {' / '.join(maps)}\n")
        parts.append(size_table(rows, maps, labels, paper=TABLE_I_COLUMNS if size == 24 else None))
        parts.append("")
        beside = comparable_table(rows, maps)
        if beside:
            parts += ["Counted differently, beside the search complexity above:\n", *beside, ""]
    parts.append("How the paper's numbers differ from ours, in one line each:\n")
    parts.extend(f"- {line}" for line in PAPER_DIFFERENCES)
    return "\n".join(parts)


TABLE_I_COLUMNS = {column: {metric: TABLE_I[metric][column] for metric in TABLE_I}
                   for column in TABLE_I["path_length"]}
