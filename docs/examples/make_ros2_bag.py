"""Writes the ROS 2 example beside this file: MovingAI's 8room_000 (512x512, eight rooms joined by doors) as a
`nav_msgs/msg/OccupancyGrid` on /map in the bag folder `rooms-bag/` (sqlite3 storage), at 0.05 m a cell with its
origin at (-12.8, -12.8), so the map frame's (0, 0) is the map's centre, as a SLAM map often has it.

    .venv/bin/python docs/examples/make_ros2_bag.py
"""

from __future__ import annotations

import shutil
from pathlib import Path

import numpy as np
from rosbags.rosbag2 import Writer

from llmastar.grid.movingai import load_movingai
from llmastar.grid.ros_bag import typestore

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[1]
SOURCE = ROOT / "tests" / "data" / "shared" / "benchmarks" / "movingai" / "8room_000.map"
RESOLUTION = 0.05
ORIGIN = (-12.8, -12.8)


def main() -> None:
    free = load_movingai(SOURCE).free
    store = typestore()
    types = store.types
    stamp = types["builtin_interfaces/msg/Time"](sec=0, nanosec=0)
    origin = types["geometry_msgs/msg/Pose"](
        position=types["geometry_msgs/msg/Point"](x=ORIGIN[0], y=ORIGIN[1], z=0.0),
        orientation=types["geometry_msgs/msg/Quaternion"](x=0.0, y=0.0, z=0.0, w=1.0),
    )
    height, width = free.shape
    info = types["nav_msgs/msg/MapMetaData"](
        map_load_time=stamp, resolution=RESOLUTION, width=width, height=height, origin=origin
    )
    data = np.flipud(np.where(free, 0, 100)).reshape(-1).astype(np.int8)  # ROS rows run from the bottom up
    message = types["nav_msgs/msg/OccupancyGrid"](
        header=types["std_msgs/msg/Header"](stamp=stamp, frame_id="map"), info=info, data=data
    )
    out = HERE / "rooms-bag"
    shutil.rmtree(out, ignore_errors=True)
    with Writer(out, version=8) as writer:
        connection = writer.add_connection("/map", "nav_msgs/msg/OccupancyGrid", typestore=store)
        writer.write(connection, 1, store.serialize_cdr(message, "nav_msgs/msg/OccupancyGrid"))


if __name__ == "__main__":
    main()
