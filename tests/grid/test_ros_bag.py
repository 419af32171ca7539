"""ROS 2 bags read and written with the real `rosbags`: maps in, paths out, both storage formats."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
from rosbags.highlevel import AnyReader
from rosbags.rosbag2 import StoragePlugin, Writer

from llmastar.errors import InputError, MapFormatError
from llmastar.grid.frame import Pose
from llmastar.grid.load import load_map
from llmastar.grid.path_out import check_path_out, write_path
from llmastar.grid.ros_bag import cost_bytes, typestore

STORE = typestore()
T = STORE.types


def grid_message(values: np.ndarray, resolution: float, origin: tuple[float, float, float], declared=None):
    """An OccupancyGrid whose data rows run from the bottom up, as ROS's do (values given top row first)."""
    height, width = declared or values.shape
    x, y, yaw = origin
    pose = T["geometry_msgs/msg/Pose"](
        position=T["geometry_msgs/msg/Point"](x=x, y=y, z=0.0),
        orientation=T["geometry_msgs/msg/Quaternion"](x=0.0, y=0.0, z=math.sin(yaw / 2), w=math.cos(yaw / 2)),
    )
    stamp = T["builtin_interfaces/msg/Time"](sec=0, nanosec=0)
    info = T["nav_msgs/msg/MapMetaData"](
        map_load_time=stamp, resolution=resolution, width=width, height=height, origin=pose
    )
    header = T["std_msgs/msg/Header"](stamp=stamp, frame_id="map")
    data = np.flipud(values).reshape(-1).astype(np.int8)
    return T["nav_msgs/msg/OccupancyGrid"](header=header, info=info, data=data)


def write_bag(folder: Path, messages: list[tuple[str, str, object]], plugin=StoragePlugin.SQLITE3) -> Path:
    with Writer(folder, version=9, storage_plugin=plugin) as writer:
        connections = {}
        for k, (topic, kind, message) in enumerate(messages):
            if topic not in connections:
                connections[topic] = writer.add_connection(topic, kind, typestore=STORE)
            writer.write(connections[topic], k + 1, STORE.serialize_cdr(message, kind))
    return folder


ROOM = np.zeros((4, 5), dtype=np.int64)
ROOM[1, 0:4] = 100  # a wall
ROOM[3, 4] = -1  # unknown


@pytest.mark.parametrize("plugin,suffix", [(StoragePlugin.SQLITE3, ".db3"), (StoragePlugin.MCAP, ".mcap")])
@pytest.mark.parametrize(
    "resolution,origin", [(0.05, (0.0, 0.0, 0.0)), (1.0, (-4.5, 12.25, 0.0)), (0.05, (3.0, 1.0, 0.3))]
)
def test_a_recorded_map_reads_back_in_its_frame(tmp_path, plugin, suffix, resolution, origin) -> None:
    folder = write_bag(
        tmp_path / "bag", [("/map", "nav_msgs/msg/OccupancyGrid", grid_message(ROOM, resolution, origin))], plugin
    )
    for given in (folder, next(folder.glob(f"*{suffix}"))):  # the folder, or its storage file
        grid = load_map(str(given)).grid
        assert grid.free.tolist() == (ROOM == 0).tolist()  # the wall and the unknown cell blocked, rows as drawn
        assert grid.resolution == pytest.approx(resolution)
        assert grid.origin == pytest.approx(origin)
        assert grid.frame_id == "map"


def test_the_latest_map_wins_and_unknown_may_be_free(tmp_path) -> None:
    older = np.zeros((4, 5), dtype=np.int64)
    folder = write_bag(
        tmp_path / "bag",
        [
            ("/map", "nav_msgs/msg/OccupancyGrid", grid_message(older, 1.0, (0, 0, 0))),
            ("/map", "nav_msgs/msg/OccupancyGrid", grid_message(ROOM, 1.0, (0, 0, 0))),
        ],
    )
    assert not load_map(str(folder)).grid.free[3, 4]
    assert load_map(str(folder), unknown_is_free=True).grid.free[3, 4]


def test_a_costmap_topic_reads_as_nav2_costs(tmp_path) -> None:
    costs = np.array([[0, 50, 98, 99, 100, -1]], dtype=np.int64)
    folder = write_bag(
        tmp_path / "bag",
        [("/global_costmap/costmap", "nav_msgs/msg/OccupancyGrid", grid_message(costs, 0.05, (0, 0, 0)))],
    )
    loaded = load_map(str(folder), map_topic="/global_costmap/costmap")
    assert loaded.costs is not None
    assert loaded.costs.tolist() == [[0, 128, 252, 253, 254, 255]]
    assert loaded.grid.free.tolist() == [[True, True, True, True, False, False]]
    assert cost_bytes(np.array([1])).tolist() == [1]


def test_bad_bags_are_one_sentence_each(tmp_path) -> None:
    good = grid_message(ROOM, 1.0, (0, 0, 0))
    folder = write_bag(tmp_path / "bag", [("/map", "nav_msgs/msg/OccupancyGrid", good)])
    with pytest.raises(MapFormatError, match=r"has no topic /scan \(its topics: /map\)"):
        load_map(str(folder), map_topic="/scan")
    path = T["nav_msgs/msg/Path"](header=good.header, poses=[])
    other = write_bag(tmp_path / "other", [("/map", "nav_msgs/msg/Path", path)])
    with pytest.raises(MapFormatError, match=r"/map carries nav_msgs/msg/Path, not nav_msgs/msg/OccupancyGrid"):
        load_map(str(other))
    wrong = write_bag(
        tmp_path / "wrong", [("/map", "nav_msgs/msg/OccupancyGrid", grid_message(ROOM, 1.0, (0, 0, 0), (6, 5)))]
    )
    with pytest.raises(MapFormatError, match=r"says 5x6 cells but holds 20 values"):
        load_map(str(wrong))
    flat = write_bag(tmp_path / "flat", [("/map", "nav_msgs/msg/OccupancyGrid", grid_message(ROOM, 0.0, (0, 0, 0)))])
    with pytest.raises(MapFormatError, match=r"resolution of 0 m a cell; it must be positive"):
        load_map(str(flat))
    with Writer(tmp_path / "empty", version=9) as writer:
        writer.add_connection("/map", "nav_msgs/msg/OccupancyGrid", typestore=STORE)
    with pytest.raises(MapFormatError, match="holds no message on /map"):
        load_map(str(tmp_path / "empty"))
    damaged = tmp_path / "damaged.db3"
    damaged.write_bytes(b"not a database at all" * 10)
    with pytest.raises(MapFormatError, match="not a readable ROS 2 bag"):
        load_map(str(damaged))
    with pytest.raises(MapFormatError, match="--map-topic names a topic of a ROS 2 bag"):
        load_map("aisle-24", map_topic="/map")


def test_a_path_goes_out_as_json_csv_or_a_bag(tmp_path) -> None:
    poses = [Pose(1.0, 2.0, 0.0), Pose(1.5, 2.5, math.pi / 4)]
    write_path(tmp_path / "p.json", poses, "map")
    assert '"frame_id": "map"' in (tmp_path / "p.json").read_text()
    write_path(tmp_path / "p.csv", poses, "map")
    assert (tmp_path / "p.csv").read_text().splitlines()[0] == "x,y,yaw"
    write_path(tmp_path / "plan", poses, "odom")
    with AnyReader([tmp_path / "plan"], default_typestore=STORE) as reader:
        (connection,) = reader.connections
        assert (connection.topic, connection.msgtype) == ("/plan", "nav_msgs/msg/Path")
        (message,) = [reader.deserialize(raw, c.msgtype) for c, _, raw in reader.messages()]
    assert message.header.frame_id == "odom"
    back = [
        (p.pose.position.x, p.pose.position.y, 2 * math.atan2(p.pose.orientation.z, p.pose.orientation.w))
        for p in message.poses
    ]
    assert [v for pose in back for v in pose] == pytest.approx([1.0, 2.0, 0.0, 1.5, 2.5, math.pi / 4])
    with pytest.raises(InputError, match="exists already"):
        check_path_out(tmp_path / "plan")
    with pytest.raises(InputError, match="does not exist"):
        check_path_out(tmp_path / "nowhere" / "p.json")
