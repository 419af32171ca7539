"""The robots of docs/guides/robots.md, measured: the commands it shows, run on the ROS example map (docs/examples,
made by make_ros_example.py) with --json, and what each reported. Writes the robot-example block of BENCHMARKS.md.

    .venv/bin/python benchmarks/robot_example.py
"""

from __future__ import annotations

import json
import shlex
import subprocess
import sys
import tempfile
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

from markers import write_block

ROOT = Path(__file__).resolve().parents[1]
QUERY = "--map docs/examples/berlin.yaml --start 6,22 --goal 255,253"
#: Each row: what it shows, and the options after the query.
RUNS = [
    ("a point robot", "--planner astar"),
    ("radius 0.5 m", "--planner astar --robot-radius 0.5"),
    ("radius 0.5 m, inflation to 1.5 m", "--planner astar --robot-radius 0.5 --inflation-radius 1.5 --cost-scaling 2"),
    ("the example costmap", "--planner astar --costmap docs/examples/berlin-costs.png"),
    ("the costmap, oracle-advised llm-astar", "--planner llm-astar --advisor oracle --costmap docs/examples/berlin-costs.png"),
    ("radius and inflation, walking unseen", "--planner dstar-lite --robot-radius 0.5 --inflation-radius 1.5 --cost-scaling 2 --sensing 5"),
    ("the same walk, repeated A*", "--planner astar --robot-radius 0.5 --inflation-radius 1.5 --cost-scaling 2 --sensing 5"),
]


def run(options: str) -> dict:
    done = subprocess.run(
        [str(ROOT / ".venv" / "bin" / "llmastar"), "plan", *shlex.split(QUERY), *shlex.split(options), "--json"],
        cwd=ROOT, capture_output=True, text=True, check=True,
    )
    return json.loads(done.stdout)


def main() -> None:
    lines = [
        "| robot | options | cells | length m | cost | footprint-only cells | replans | search ms |",
        "|---|---|---:|---:|---:|---:|---:|---:|",
    ]
    for label, options in RUNS:
        record = run(options)
        robot = record.get("robot") or {}
        length = record["octile_cost"] * 0.25
        lines.append(
            f"| {label} | `{options}` | {record['path_length']} | {length:.2f} | {record['cost']:.1f} "
            f"| {robot.get('inflated_cells', 0):,} | {record.get('replans', '')} | {1000 * record['search_s']:.1f} |"
        )
        print(lines[-1], flush=True)
    with tempfile.TemporaryDirectory() as folder:
        gif = Path(folder) / "walk.gif"
        subprocess.run(
            [str(ROOT / ".venv" / "bin" / "llmastar"), "plan", *shlex.split(QUERY), "--planner", "dstar-lite",
             "--robot-radius", "0.5", "--inflation-radius", "1.5", "--cost-scaling", "2", "--sensing", "5", "--animation", str(gif)],
            cwd=ROOT, capture_output=True, check=True,
        )
        (ROOT / "docs" / "robot-walk.png").write_bytes(gif.with_suffix(".png").read_bytes())
    text = (
        f"Each row is `.venv/bin/llmastar plan {QUERY} OPTIONS --json`; the cost is under the costmap where there is one "
        "(else the length in cells), the length is in metres (0.25 m a cell)\n\n" + "\n".join(lines) + "\n"
    )
    write_block("robot-example", text)


if __name__ == "__main__":
    main()
