"""A plan handed to a robot: its poses in the map frame written as JSON, CSV or a ROS 2 bag with one
`nav_msgs/msg/Path` on /plan (sqlite3 storage, what ros2 bag records by default), chosen by the file's suffix."""

from __future__ import annotations

import csv
import json
import shutil
from collections.abc import Sequence
from pathlib import Path

from llmastar.errors import InputError
from llmastar.grid.frame import Pose, quaternion_of

PATH_TOPIC = "/plan"


def write_path(out: Path, poses: Sequence[Pose], frame_id: str, stamp_ns: int = 0) -> None:
    """Write the poses by `out`'s suffix: .json, .csv, else a bag folder (refused when it exists)."""
    out = Path(out)
    suffix = out.suffix.lower()
    try:
        if suffix == ".json":
            rows = [{"x": p.x, "y": p.y, "yaw": p.yaw} for p in poses]
            out.write_text(json.dumps({"frame_id": frame_id, "poses": rows}, indent=1) + "\n")
        elif suffix == ".csv":
            with out.open("w", newline="") as handle:
                writer = csv.writer(handle)
                writer.writerow(["x", "y", "yaw"])
                writer.writerows([[repr(p.x), repr(p.y), repr(p.yaw)] for p in poses])
        else:
            _write_bag(out, poses, frame_id, stamp_ns)
    except OSError as error:
        raise InputError(f"cannot write the path to {out} ({error.strerror or error}).") from None


def check_path_out(out: Path) -> None:
    """Refused before planning: a bag folder that exists (rosbags will not write into one), or no parent."""
    out = Path(out)
    if out.suffix.lower() not in (".json", ".csv") and out.exists():
        raise InputError(f"--path-out {out}: a bag is written as a new folder and {out} exists already.")
    if not out.parent.is_dir():
        raise InputError(f"--path-out {out}: the folder {out.parent} does not exist.")


def _write_bag(out: Path, poses: Sequence[Pose], frame_id: str, stamp_ns: int) -> None:
    from rosbags.rosbag2 import Writer

    from llmastar.grid.ros_bag import typestore

    store = typestore()
    types = store.types
    time = types["builtin_interfaces/msg/Time"](sec=stamp_ns // 10**9, nanosec=stamp_ns % 10**9)
    header = types["std_msgs/msg/Header"](stamp=time, frame_id=frame_id)
    point, quaternion = types["geometry_msgs/msg/Point"], types["geometry_msgs/msg/Quaternion"]
    stamped = [
        types["geometry_msgs/msg/PoseStamped"](
            header=header,
            pose=types["geometry_msgs/msg/Pose"](
                position=point(x=p.x, y=p.y, z=0.0),
                orientation=quaternion(**dict(zip("xyzw", quaternion_of(p.yaw)))),
            ),
        )
        for p in poses
    ]
    message = types["nav_msgs/msg/Path"](header=header, poses=stamped)
    try:
        with Writer(out, version=8) as writer:
            connection = writer.add_connection(PATH_TOPIC, "nav_msgs/msg/Path", typestore=store)
            writer.write(connection, stamp_ns, store.serialize_cdr(message, "nav_msgs/msg/Path"))
    except Exception:
        shutil.rmtree(out, ignore_errors=True)  # nothing half-written is left behind
        raise
