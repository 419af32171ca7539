"""`llmastar plan` in a robot's stack: a ROS 2 bag as the map, poses in metres, smoothing, the path written out."""

from __future__ import annotations

import json
import math
from pathlib import Path

import pytest
from rosbags.highlevel import AnyReader
from typer.testing import CliRunner

from llmastar.cli import app
from llmastar.grid.ros_bag import typestore

ROOT = Path(__file__).resolve().parents[2]
BAG = str(ROOT / "docs" / "examples" / "rooms-bag")
runner = CliRunner()


def plan(*args: str) -> tuple[int, str]:
    result = runner.invoke(app, ["plan", *args])
    return result.exit_code, result.output


def test_pose_to_pose_on_a_bag_with_the_path_in_metres(tmp_path) -> None:
    code, out = plan(
        "--map",
        BAG,
        "--start-pose",
        "-11,-11",
        "--goal-pose",
        "11,10.5,1.5708",
        "--smooth",
        "--json",
        "--path-out",
        str(tmp_path / "plan"),
    )
    assert code == 0, out
    record = json.loads(next(line for line in out.splitlines() if line.startswith("{")))
    assert record["frame"] == {
        "frame_id": "map",
        "resolution": pytest.approx(0.05),
        "origin": [-12.8, -12.8, 0.0],
        "unit": "m",
    }
    x, y, _ = record["path_poses"][0]
    assert abs(x + 11) <= 0.025 and abs(y + 11) <= 0.025
    assert record["any_angle_length"] < record["octile_cost"]  # both lengths reported; the smoothed is shorter
    with AnyReader([tmp_path / "plan"], default_typestore=typestore()) as reader:
        (message,) = [reader.deserialize(raw, c.msgtype) for c, _, raw in reader.messages()]
    assert len(message.poses) == len(record["any_angle_poses"])
    last = message.poses[-1].pose
    assert 2 * math.atan2(last.orientation.z, last.orientation.w) == pytest.approx(1.5708)
    assert (last.position.x, last.position.y) == pytest.approx(tuple(record["any_angle_poses"][-1][:2]))


def test_the_summary_shows_both_lengths_and_csv_is_written(tmp_path) -> None:
    code, out = plan(
        "--map",
        BAG,
        "--start-pose",
        "-11,-11",
        "--goal-pose",
        "11,10.5",
        "--planner",
        "theta-star",
        "--path-out",
        str(tmp_path / "plan.csv"),
    )
    assert code == 0, out
    assert "any-angle path" in out and " m)" in out
    rows = (tmp_path / "plan.csv").read_text().splitlines()
    assert rows[0] == "x,y,yaw" and len(rows) >= 3


@pytest.mark.parametrize(
    "args,says",
    [
        (("--start-pose", "-11,-11", "--goal-pose", "-0.775,-0.025"), "falls in cell (256, 240), an obstacle"),
        (("--start-pose", "-30,0", "--goal-pose", "1,1"), "off the 512x512 map"),
        (("--start-pose", "a,b", "--goal-pose", "1,1"), "--start-pose must be 'X,Y' or 'X,Y,YAW'"),
        (("--start", "3,3", "--start-pose", "1,1", "--goal-pose", "2,2"), "as a cell or as a pose, not both"),
        (("--start-pose", "1,1", "--goal-pose", "2,2", "--map-topic", "/scan"), "has no topic /scan"),
    ],
)
def test_bad_poses_and_topics_are_one_sentence(args, says, tmp_path) -> None:
    code, out = plan("--map", BAG, *args, "--path-out", str(tmp_path / "p.json"))
    assert code != 0 and says in out and "Traceback" not in out
    assert not (tmp_path / "p.json").exists()  # nothing written


def test_a_topic_for_a_map_that_is_no_bag_is_refused() -> None:
    code, out = plan("--map", "aisle-24", "--map-topic", "/map")
    assert code != 0 and "--map-topic names a topic of a ROS 2 bag" in out
