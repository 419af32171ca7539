"""Copy a `bench paper` run's table into BENCHMARKS.md (between the paper-suite markers), with the
command and the machine it came from.

    .venv/bin/llmastar bench paper --runs 1 --out results/paper-full
    .venv/bin/python benchmarks/paper_table.py results/paper-full
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

from markers import write_block


def main() -> None:
    folder = Path(sys.argv[1] if len(sys.argv) > 1 else "results/paper-full")
    summary = json.loads((folder / "summary.json").read_text())
    table = (folder / "table.md").read_text().split("\n", 2)[2]
    header = (f"`llmastar bench paper --runs {summary['runs']} --out {folder}` on {summary['cpus']} cores "
              f"({summary['machine']}), LLM `{summary['llm']['spec']}` at temperature "
              f"{summary['llm']['temperature']}, PPO {summary['ppo_episodes']} episodes, "
              f"{summary['seconds_this_run']} s for the whole run.\n\n")
    write_block("paper-suite", header + table)


if __name__ == "__main__":
    main()
