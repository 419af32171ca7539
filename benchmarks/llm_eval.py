"""`llmastar llm eval` with the embedded model on the nine paper maps and three generated ones (20 move
questions a map), and the noisy-oracle curve beside it, with move questions asked three ways: the paper's
question (the default list mode: the cell, where the robot came from, the valid moves), the same with
`--move-numbers` (each valid move's g + h = f: our addition), and scores mode. Writes BENCHMARKS.md between
the llm-eval markers. Replies are recorded in results/llm-eval/embedded.jsonl, so a rerun asks only what is
missing (sub-goal and waypoint questions are the same in every mode).

    .venv/bin/python benchmarks/llm_eval.py
"""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

from markers import write_block

ROOT = Path(__file__).resolve().parents[1]
OUT = ROOT / "results" / "llm-eval"
MOVE_KEYS = ("best_move_optimal", "move_recall", "move_precision", "move_f1", "moves_per_reply")
OTHER_KEYS = ("subgoals_valid", "subgoal_on_optimal_path", "cost_to_go_removed", "waypoints_valid", "waypoint_detour")


#: How move questions are asked: a label, and the flags that ask them so.
MODES = {
    "list (the paper's question)": ["--move-advice", "list"],
    "list --move-numbers": ["--move-advice", "list", "--move-numbers"],
    "scores": ["--move-advice", "scores"],
}


def evaluate(mode: str) -> dict:
    folder = OUT / mode.split(" ")[0] / ("numbers" if "numbers" in mode else "plain")
    subprocess.run([sys.executable, "-m", "llmastar.cli", "llm", "eval", *MODES[mode], "--out", str(folder),
                    "--llm-cache", str(OUT / "embedded.jsonl"), "--no-progress"], check=True, cwd=ROOT)
    return json.loads((folder / "eval.json").read_text())


def number(value: float | None) -> str:
    return "-" if value is None else f"{value:.3f}"


def main() -> None:
    OUT.mkdir(parents=True, exist_ok=True)
    records = {mode: evaluate(mode) for mode in MODES}
    first = records[next(iter(MODES))]
    model = first["model"]
    lines = [f"{first['questions']} questions on {len(first['maps'])} maps ({', '.join(first['maps'])}); the "
             "noisy oracle is averaged over 10 draws.\n",
             "| answerer | best move optimal | move recall | move precision | move F1 | moves per reply |",
             "|---|---|---|---|---|---|"]
    for mode, record in records.items():
        lines.append(f"| {model}, {mode} | " + " | ".join(number(record["scores"][model][k])
                                                                   for k in MOVE_KEYS) + " |")
    for name, scores in first["scores"].items():
        if name != model:
            lines.append(f"| {name} | " + " | ".join(number(scores[k]) for k in MOVE_KEYS) + " |")
    lines += ["", "| answerer | sub-goals valid | sub-goals on an optimal path | cost-to-go removed | waypoints "
                  "valid | waypoint detour |", "|---|---|---|---|---|---|"]
    for name, scores in first["scores"].items():
        lines.append(f"| {name} | " + " | ".join(number(scores[k]) for k in OTHER_KEYS) + " |")
    lines += ["", "| move questions | moves placed at | sub-goals placed at | waypoints placed at |", "|---|---|---|---|"]
    for mode, record in records.items():
        places = record["placements"]
        lines.append(f"| {mode} | " + " | ".join(places[k]["text"] if places[k] else "-"
                                                 for k in ("moves", "subgoals", "waypoints")) + " |")
    lines += [""] + [f"- {mode}: {record['prediction']}" for mode, record in records.items()]
    write_block("llm-eval", "\n".join(lines))
    print("\n".join(lines))


if __name__ == "__main__":
    main()
