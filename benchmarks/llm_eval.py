"""`llmastar llm eval` with the embedded model, move advice as a list and as scores, on the nine paper
maps and three generated ones (20 move questions a map), and the noisy-oracle curve beside it. Writes
BENCHMARKS.md between the llm-eval markers. Replies are recorded in results/llm-eval/embedded.jsonl, so a
rerun asks only what is missing (sub-goal and waypoint questions are the same in both modes).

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


def evaluate(mode: str) -> dict:
    folder = OUT / mode
    subprocess.run([sys.executable, "-m", "llmastar.cli", "llm", "eval", "--move-advice", mode, "--out", str(folder),
                    "--llm-cache", str(OUT / "embedded.jsonl"), "--no-progress"], check=True, cwd=ROOT)
    return json.loads((folder / "eval.json").read_text())


def number(value: float | None) -> str:
    return "-" if value is None else f"{value:.3f}"


def main() -> None:
    OUT.mkdir(parents=True, exist_ok=True)
    records = {mode: evaluate(mode) for mode in ("list", "scores")}
    first = records["list"]
    model = first["model"]
    lines = [f"{first['questions']} questions on {len(first['maps'])} maps ({', '.join(first['maps'])}); the "
             "noisy oracle is averaged over 10 draws.\n",
             "| answerer | best move optimal | move recall | move precision | move F1 | moves per reply |",
             "|---|---|---|---|---|---|"]
    for mode, record in records.items():
        lines.append(f"| {model}, move advice {mode} | " + " | ".join(number(record["scores"][model][k])
                                                                   for k in MOVE_KEYS) + " |")
    for name, scores in first["scores"].items():
        if name != model:
            lines.append(f"| {name} | " + " | ".join(number(scores[k]) for k in MOVE_KEYS) + " |")
    lines += ["", "| answerer | sub-goals valid | sub-goals on an optimal path | cost-to-go removed | waypoints "
                  "valid | waypoint detour |", "|---|---|---|---|---|---|"]
    for name, scores in first["scores"].items():
        lines.append(f"| {name} | " + " | ".join(number(scores[k]) for k in OTHER_KEYS) + " |")
    lines += ["", "| move advice | moves placed at | sub-goals placed at | waypoints placed at |", "|---|---|---|---|"]
    for mode, record in records.items():
        places = record["placements"]
        lines.append(f"| {mode} | " + " | ".join(places[k]["text"] if places[k] else "-"
                                                 for k in ("moves", "subgoals", "waypoints")) + " |")
    lines += [""] + [f"- {mode}: {record['prediction']}" for mode, record in records.items()]
    write_block("llm-eval", "\n".join(lines))
    print("\n".join(lines))


if __name__ == "__main__":
    main()
