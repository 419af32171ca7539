"""The `paper` suite: the nine paper maps through every planner, a table beside Table I, and figures."""

from __future__ import annotations

import csv
import json
import platform
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from llmastar.bench.paper_numbers import PAPER_MAP_ORDER, TABLE_I
from llmastar.errors import InputError
from llmastar.grid.builtin import PAPER_MAPS
from llmastar.report import result_record
from llmastar.search.motion import MotionModel
from llmastar.search.planners import Planner, get_planner
from llmastar.search.problem import Problem


@dataclass(frozen=True)
class Row:
    """One planner row of the suite: a label, the planner and the motion model it runs under."""

    label: str
    planner: Planner
    motion: MotionModel


def classical_rows() -> list[Row]:
    default = MotionModel()
    return [
        Row("A* (textbook)", get_planner("astar"), default),
        Row("A* (authors' ranking)", get_planner("astar", ranking="seed"), MotionModel(corner_cutting=True)),
        Row("weighted A* (w = 2)", get_planner("wastar", weight=2.0), default),
        Row("greedy best-first", get_planner("gbfs"), default),
        Row("Dijkstra", get_planner("dijkstra"), default),
    ]


RESULT_COLUMNS = ("row", "planner", "map", "status", "path_length", "moves", "cost", "octile_cost", "mdt",
                  "search_complexity", "expanded", "open_size", "closed_size", "llm_calls", "prompt_tokens",
                  "completion_tokens", "search_s", "wall_s", "corner_cutting")


def _run(rows: list[Row], out: Path, figures: bool) -> list[dict[str, Any]]:
    from llmastar.viz import draw, save_figure

    records = []
    figure_dir = out / "figures"
    if figures:
        figure_dir.mkdir(parents=True, exist_ok=True)
    for name, paper_map in PAPER_MAPS.items():
        grid = paper_map.grid()
        for row in rows:
            problem = Problem(grid, paper_map.start, paper_map.goal, row.motion)
            result = row.planner.plan(problem, trace=figures)
            record = result_record(result, problem, name)
            record["row"] = row.label
            record["corner_cutting"] = row.motion.corner_cutting
            records.append(record)
            if figures:
                title = (f"{row.label} on {name}: {record['path_length']} cells, MDT {record['mdt']}, "
                         f"search complexity {record['search_complexity']}")
                save_figure(draw(grid, problem.start, problem.goal, result, title),
                            figure_dir / f"{name}__{result.planner}.png")
    return records


def _fmt(value: float) -> str:
    return f"{value:g}" if float(value).is_integer() else f"{value:.2f}"


def markdown_tables(records: list[dict[str, Any]]) -> str:
    """Table I's layout for every size, with the paper's own numbers under ours for the 24x24 maps."""
    labels = list(dict.fromkeys(r["row"] for r in records))
    by_key = {(r["row"], r["map"]): r for r in records}
    metrics = (("path_length", "path length (cells)"), ("mdt", "MDT"), ("search_complexity", "search complexity"))
    parts = []
    for size in (24, 16, 32):
        maps = [m for m in PAPER_MAPS if m.endswith(f"-{size}")]
        parts.append(f"### {size}x{size} maps ({' / '.join(maps)})\n")
        parts.append("| planner | " + " | ".join(title for _, title in metrics) + " |")
        parts.append("|---|" + "---|" * len(metrics))
        for label in labels:
            cells = [" / ".join(_fmt(by_key[(label, m)][key]) for m in maps) for key, _ in metrics]
            parts.append(f"| {label} | " + " | ".join(cells) + " |")
        if size == 24:
            for column in TABLE_I["path_length"]:
                cells = [" / ".join(_fmt(v) for v in TABLE_I[key][column]) for key, _ in metrics]
                parts.append(f"| paper: {column} | " + " | ".join(cells) + " |")
        parts.append("")
    return "\n".join(parts)


def run_paper_suite(out: Path, figures: bool = True, echo: Callable[[str], None] = print) -> str:
    """Run the suite into `out`; returns a short summary naming what was written."""
    out = Path(out)
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as error:
        raise InputError(f"cannot create the output folder {out} ({error.strerror}).") from None
    records = _run(classical_rows(), out, figures)
    with open(out / "results.csv", "w", newline="") as handle:
        writer = csv.DictWriter(handle, fieldnames=RESULT_COLUMNS, extrasaction="ignore")
        writer.writeheader()
        writer.writerows(records)
    (out / "results.json").write_text(json.dumps(records, indent=1))
    table = markdown_tables(records)
    (out / "table.md").write_text("# Paper maps, classical planners\n\n" + table)
    seed_row = [by["search_complexity"] for by in records
                if by["row"] == "A* (authors' ranking)" and by["map"] in PAPER_MAP_ORDER]
    summary = {"machine": platform.platform(), "python": platform.python_version(),
               "maps": list(PAPER_MAPS), "rows": list(dict.fromkeys(r["row"] for r in records)),
               "authors_astar_row_search_complexity": seed_row,
               "paper_astar_row_search_complexity": list(TABLE_I["search_complexity"]["A*"])}
    (out / "summary.json").write_text(json.dumps(summary, indent=1))
    echo(table)
    where = f"{out}/table.md, {out}/results.csv" + (f", figures in {out}/figures/" if figures else "")
    return f"wrote {where}"
