"""A robot with a size: inflation checked against brute force, nav2's cost rule, costmap files and units."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from PIL import Image

from llmastar.errors import InputError, MapFormatError
from llmastar.grid.core import Grid
from llmastar.grid.costmap import LETHAL, UNKNOWN, inflation_costs, robot_map
from llmastar.grid.ros import load_ros
from llmastar.plan_spec import PlanSpec, Robot, spec_from_leaves


def brute_force_clearance(free: np.ndarray) -> np.ndarray:
    """Every cell's distance to the nearest obstacle cell's centre, by looking at every obstacle."""
    obstacles = np.argwhere(~free)
    out = np.full(free.shape, math.inf)
    for i, j in np.ndindex(free.shape):
        if len(obstacles):
            out[i, j] = float(np.sqrt(((obstacles - (i, j)) ** 2).sum(axis=1)).min())
    return out


@settings(max_examples=60, deadline=None)
@given(st.integers(1, 12), st.integers(1, 12), st.floats(0.0, 0.5), st.integers(0, 10**6), st.floats(0.0, 4.0))
def test_inflation_blocks_exactly_the_free_cells_within_the_radius_of_an_obstacle(height, width, density, seed, radius):
    free = np.random.default_rng(seed).random((height, width)) >= density
    made = robot_map(Grid(free, "random"), radius)
    near = free & (brute_force_clearance(free) <= radius)
    assert np.array_equal(made.costmap.inflated, near)
    assert np.array_equal(made.grid.free, free & ~near)
    assert np.allclose(made.costmap.clearance[free], brute_force_clearance(free)[free])


def test_nav2s_inflation_rule_lethal_inscribed_decay_and_free():
    distance = np.array([0.0, 1.0, 1.5, 2.0, 3.0, 5.0])
    costs = inflation_costs(distance, radius=1.0, inflation_radius=3.0, scaling=1.0)
    assert costs.tolist() == [LETHAL, 253, int(252 * math.exp(-0.5)), int(252 * math.exp(-1.0)),
                              int(252 * math.exp(-2.0)), 0]


def _ros_map(tmp_path: Path, free: np.ndarray, resolution: float) -> Path:
    Image.fromarray(np.where(free, 254, 0).astype(np.uint8), mode="L").save(tmp_path / "m.pgm")
    (tmp_path / "m.yaml").write_text(f"image: m.pgm\nresolution: {resolution}\norigin: [0.0, 0.0, 0.0]\n")
    return tmp_path / "m.yaml"


def test_a_ros_map_takes_the_radius_in_metres(tmp_path):
    free = np.ones((9, 9), dtype=bool)
    free[4, 4] = False
    grid = load_ros(_ros_map(tmp_path, free, 0.05))
    assert grid.resolution == 0.05
    made = robot_map(grid, radius=0.1)  # two cells
    assert made.costmap.unit == "m"
    assert made.costmap.inflated.sum() == len([c for c in np.ndindex(9, 9) if 0 < math.dist(c, (4, 4)) <= 2])
    with pytest.raises(InputError, match=r"the start \(4, 3\) is 0.05 m from the nearest obstacle, within the "
                                         r"robot's radius of 0.1 m"):
        PlanSpec(robot=Robot(radius=0.1)).problem(grid, (4, 3), (0, 0))


def _costmap_file(tmp_path: Path, costs: np.ndarray, mode: str = "L") -> Path:
    path = tmp_path / "costs.png"
    image = Image.fromarray(costs.astype(np.uint16)) if mode == "I;16" else Image.fromarray(costs.astype(np.uint8))
    image.save(path)
    return path


def test_a_costmap_file_gives_costs_lethal_and_unknown_cells(tmp_path):
    costs = np.zeros((3, 4), dtype=np.int64)
    costs[0, 1], costs[1, 1], costs[2, 1], costs[0, 3] = 126, LETHAL, UNKNOWN, 253
    made = robot_map(Grid(np.ones((3, 4), dtype=bool)), costmap_file=_costmap_file(tmp_path, costs))
    assert not made.grid.free[1, 1] and not made.grid.free[2, 1] and made.grid.free[0, 1]
    assert made.costmap.multipliers is not None
    assert made.costmap.multipliers[0, 1] == pytest.approx(1 + 2 * 126 / 252)
    assert made.costmap.multipliers[0, 0] == 1.0


@pytest.mark.parametrize(
    "make, message",
    [
        (lambda tmp: robot_map(Grid(np.ones((3, 3), dtype=bool)), costmap_file=_costmap_file(tmp, np.zeros((3, 4)))),
         "the costmap is 3x4 but the map is 3x3"),
        (lambda tmp: robot_map(Grid(np.ones((2, 2), dtype=bool)),
                               costmap_file=_costmap_file(tmp, np.full((2, 2), 300), "I;16")),
         "costs must be 0 to 255 \\(nav2's bytes\\), not 300"),
        (lambda tmp: spec_from_leaves({"robot.radius": -1.0}), "--robot-radius must be at least 0.0, not -1.0"),
        (lambda tmp: PlanSpec(robot=Robot(costmap=tmp / "c.png", inflation_radius=2.0)).problem(
            Grid(np.ones((2, 2), dtype=bool)), (0, 0), (1, 1)), "--costmap and --inflation-radius both give costs"),
        (lambda tmp: robot_map(Grid(np.ones((2, 2), dtype=bool)), costmap_file=tmp / "missing.png"),
         "no such image file"),
    ],
    ids=["another size", "costs out of range", "negative radius", "two sources of costs", "missing file"],
)
def test_bad_robot_inputs_are_one_sentence(tmp_path, make, message):
    with pytest.raises((InputError, MapFormatError), match=message) as raised:
        make(tmp_path)
    assert str(raised.value).count(". ") == 0 and str(raised.value).endswith(".")
