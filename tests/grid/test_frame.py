"""The map frame: cells to poses and back with ROS's conventions, checked by hand on a small map."""

from __future__ import annotations

import math

import numpy as np
import pytest
import yaml
from PIL import Image

from llmastar.errors import InputError
from llmastar.grid.core import Grid
from llmastar.grid.frame import MapFrame, Pose, parse_pose
from llmastar.grid.load import load_map
from llmastar.plan_spec import PlanSpec
from llmastar.plan_spec.spec import pose_cell


def test_a_cell_centre_by_hand() -> None:
    # A 3-row map at 0.5 m a cell whose lower-left corner is at (10, 20): row 2 is the bottom row.
    frame = MapFrame(0.5, (10.0, 20.0, 0.0))
    assert frame.pose_of((2, 0), height=3) == Pose(10.25, 20.25)
    assert frame.pose_of((0, 3), height=3) == Pose(11.75, 21.25)
    assert frame.cell_of(10.25, 20.25, 3) == (2, 0)
    assert frame.cell_of(11.99, 21.49, 3) == (0, 3)
    assert frame.cell_of(9.99, 20.0, 3) == (2, -1)  # off the map to the left
    assert frame.cell_of(1e308, -1e308, 3) == (-1, -1)  # far enough to overflow: off the map, not an error


def test_a_rotated_origin_turns_the_map_about_its_corner() -> None:
    # Origin yaw 90 degrees: the map's x axis points along the frame's y.
    frame = MapFrame(1.0, (0.0, 0.0, math.pi / 2))
    pose = frame.pose_of((0, 0), height=1)
    assert pose.x == pytest.approx(-0.5) and pose.y == pytest.approx(0.5)
    assert frame.cell_of(pose.x, pose.y, 1) == (0, 0)


@pytest.mark.parametrize("origin", [(0.0, 0.0, 0.0), (-3.2, 7.5, 0.0), (1.0, -2.0, 0.7)])
@pytest.mark.parametrize("resolution", [0.05, 1.0])
def test_every_cell_round_trips(origin: tuple[float, float, float], resolution: float) -> None:
    frame = MapFrame(resolution, origin)
    for cell in [(0, 0), (4, 7), (9, 2)]:
        pose = frame.pose_of(cell, height=10)
        assert frame.cell_of(pose.x, pose.y, 10) == cell


def test_path_poses_face_the_next_cell() -> None:
    poses = MapFrame().poses([(2, 0), (2, 1), (1, 2)], height=3)
    assert [p.yaw for p in poses] == pytest.approx([0.0, math.pi / 4, math.pi / 4])


def test_a_pose_is_refused_in_one_sentence() -> None:
    with pytest.raises(InputError, match=r"--start-pose must be 'X,Y' or 'X,Y,YAW'"):
        parse_pose("1,two", "--start-pose")
    grid = Grid(np.array([[True, False], [True, True]]), "tiny", 0.5, (1.0, 1.0, 0.0))
    with pytest.raises(
        InputError, match=r"goal-pose \(1.6, 1.9\) m in the map frame falls in cell \(0, 1\), an obstacle"
    ):
        pose_cell(grid, Pose(1.6, 1.9), "goal-pose")
    with pytest.raises(InputError, match=r"falls in cell \(2, 0\), off the 2x2 map"):
        pose_cell(grid, Pose(1.2, 0.9), "start-pose")


def test_a_ros_map_keeps_its_origin_and_plans_from_poses(tmp_path) -> None:
    free = np.full((4, 6), 254, dtype=np.uint8)
    free[1, 1:5] = 0  # a wall on row 1
    Image.fromarray(free).save(tmp_path / "room.pgm")
    meta = {
        "image": "room.pgm",
        "resolution": 0.05,
        "origin": [2.0, -1.0, 0.0],
        "occupied_thresh": 0.65,
        "free_thresh": 0.196,
        "negate": 0,
    }
    (tmp_path / "room.yaml").write_text(yaml.safe_dump(meta))
    loaded = load_map(str(tmp_path / "room.yaml"))
    assert loaded.grid.origin == (2.0, -1.0, 0.0)
    # The bottom-left cell (3, 0) has its centre 2.5 cm in from the origin on both axes.
    problem = PlanSpec.of("astar").query_problem(
        loaded, None, None, "", ("--start", "--goal"), (Pose(2.025, -0.975), Pose(2.275, -0.825))
    )
    assert (problem.start, problem.goal) == ((3, 0), (0, 5))
