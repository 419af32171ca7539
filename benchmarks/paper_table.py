"""Write a `bench paper` results folder's table into BENCHMARKS.md, between the markers of the block named
after the folder (paper-suite by default), with the command that ran it, the machine it came from and the
rows of the suite that are not in the folder's results (a run narrowed with --maps or --rows, or stopped
early). The table is made from results.csv, as `bench paper` makes table.md, so a folder filled by several
runs is one table.

    .venv/bin/llmastar bench paper --runs 1 --out results/paper-full
    .venv/bin/python benchmarks/paper_table.py results/paper-full
    .venv/bin/python benchmarks/paper_table.py results/paper-t07 paper-temperature
    .venv/bin/python benchmarks/paper_table.py results/paper-lfl32 paper-like-for-like-32
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

from llmastar.bench.executor import read_rows
from llmastar.bench.suites.paper import ROWS, paper_tables
from llmastar.grid.builtin import PAPER_MAPS
from markers import write_block

ALL_GROUPS = ["classical", "llm", "oracle", "ppo"]
#: The blocks it writes: the whole suite, the like-for-like rows in scores mode, three runs at temperature 0.7,
#: and the like-for-like row in list mode on the 32x32 maps (the one row the suite's folder lacks).
BLOCKS = ("paper-suite", "paper-scores", "paper-temperature", "paper-like-for-like-32")


def bench_command(folder: Path, summary: dict, rows: list[dict]) -> str:
    """The one `bench paper` command line that fills the folder as it is, its options as the summary records
    them; where runs were narrowed with --maps or --rows, the maps and rows of every run into the folder (the
    suite resumes, so that one command gives the same results)."""
    llm = summary["llm"]
    parts = ["llmastar", "bench", "paper", "--runs", str(summary["runs"])]
    if summary.get("groups", ALL_GROUPS) != ALL_GROUPS:
        parts += ["--only", ",".join(summary["groups"])]
    in_results = {"maps": {row["map"] for row in rows}, "rows": {row["row"] for row in rows}}
    order = {"maps": list(PAPER_MAPS), "rows": [paper_row.label for paper_row in ROWS]}
    for flag, key in (("--maps", "maps"), ("--rows", "rows")):
        if summary.get(key):
            named = set(summary[key]) | in_results[key]
            parts += [flag, '"' + ",".join(name for name in order[key] if name in named) + '"']
    if llm.get("temperature", 0.0) != 0.0:
        parts += ["--llm-temperature", f"{llm['temperature']:g}"]
    if llm.get("move_advice", "list") != "list":
        parts += ["--move-advice", llm["move_advice"]]
    parts += ["--out", str(folder)]
    return " ".join(parts)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("folder", nargs="?", default="results/paper-full", type=Path)
    parser.add_argument("block", nargs="?", default=BLOCKS[0], choices=BLOCKS)
    args = parser.parse_args()
    if not (args.folder / "summary.json").is_file() or not (args.folder / "results.csv").is_file():
        parser.exit(2, f"paper_table.py: {args.folder} is not a `bench paper` results folder (no summary.json and results.csv).\n")
    summary = json.loads((args.folder / "summary.json").read_text())
    rows = read_rows(args.folder / "results.csv")
    header = (f"`{bench_command(args.folder, summary, rows)}` on {summary['cpus']} cores "
              f"({summary['machine']}), LLM `{summary['llm']['spec']}` at temperature "
              f"{summary['llm']['temperature']}, PPO {summary['ppo_episodes']} episodes, "
              f"{summary['seconds_this_run']} s for its last run.{not_run(rows, summary)}\n\n")
    write_block(args.block, header + paper_tables(rows))


def not_run(rows: list[dict], summary: dict) -> str:
    """The rows that have no result here on some of the nine maps, one sentence per row: rows of the groups
    run, or with --rows the rows named and those with a result on some map (a folder filled by two runs), and
    with --maps likewise the maps."""
    done = {(row["row"], row["map"]) for row in rows}
    wanted = set(summary["rows"]) | {label for label, _ in done} if summary.get("rows") else None
    on = set(summary["maps"]) | {name for _, name in done} if summary.get("maps") else set(PAPER_MAPS)
    missing = []
    for paper_row in ROWS:
        if paper_row.group not in summary.get("groups", ALL_GROUPS):
            continue
        if wanted is not None and paper_row.label not in wanted:
            continue
        maps = [m for m in PAPER_MAPS if m in on and (paper_row.label, m) not in done]
        if maps:
            missing.append(f" Not in these results: {paper_row.label} on {', '.join(maps)}.")
    return "".join(missing)


if __name__ == "__main__":
    main()
