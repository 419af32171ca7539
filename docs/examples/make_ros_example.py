"""Writes the ROS map_server example beside this file: MovingAI's Berlin_0_256 (256x256 street map) as
`berlin.png` and `berlin.yaml` at 0.25 m a cell (a 64 m square of streets and blocks), and
`berlin-costs.png`, a costmap of the same size whose gray values are nav2 costs (254 on obstacles, 253
within 0.5 m of one, then falling as nav2's inflation layer has it, scaling 2, to 0 at 1.5 m), the format
`--costmap` reads.

    .venv/bin/python docs/examples/make_ros_example.py
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
from PIL import Image

from llmastar.grid.costmap import clearance, inflation_costs
from llmastar.grid.movingai import load_movingai

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[1]
SOURCE = ROOT / "tests" / "data" / "shared" / "benchmarks" / "movingai" / "Berlin_0_256.map"
RESOLUTION = 0.25


def main() -> None:
    free = load_movingai(SOURCE).free
    Image.fromarray(np.where(free, 254, 0).astype(np.uint8), mode="L").save(HERE / "berlin.png")
    (HERE / "berlin.yaml").write_text(
        f"image: berlin.png\nresolution: {RESOLUTION}\norigin: [0.0, 0.0, 0.0]\nnegate: 0\n"
        "occupied_thresh: 0.65\nfree_thresh: 0.196\n"
    )
    costs = inflation_costs(clearance(free) * RESOLUTION, radius=0.5, inflation_radius=1.5, scaling=2.0)
    Image.fromarray(costs.astype(np.uint8), mode="L").save(HERE / "berlin-costs.png")


if __name__ == "__main__":
    main()
