"""ROS 2 bags: the map a robot recorded (`nav_msgs/msg/OccupancyGrid`), read with `rosbags` (pure Python, no ROS).

A bag is its folder (with metadata.yaml) or its storage file (.db3 for sqlite3, .mcap). The latest message on the
topic is the map. An occupancy map's values (0-100, -1 unknown) are read by map_server's trinary rule with its
default thresholds (occupied above 65, free below 19.6, unknown between and at -1, blocked unless asked). A costmap
topic (its name holds 'costmap', as nav2's /global_costmap/costmap) is read as costs: nav2 publishes its cost bytes
scaled to 0-100 (253 inscribed as 99, 254 lethal as 100, 255 unknown as -1), and those are turned back into bytes.
The message's data starts at the origin's row, the bottom one; our grids keep row 0 at the top, so rows flip."""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from llmastar.errors import MapFormatError
from llmastar.grid.core import Grid
from llmastar.grid.frame import yaw_of

BAG_SUFFIXES = (".db3", ".mcap")
MAP_TYPE = "nav_msgs/msg/OccupancyGrid"
OCCUPIED_PERCENT = 65.0
FREE_PERCENT = 19.6


@dataclass(frozen=True)
class BagMap:
    grid: Grid
    #: nav2 cost bytes per cell (row 0 at the top), when the topic is a costmap.
    costs: np.ndarray | None = None


def is_bag(path: Path) -> bool:
    return path.suffix.lower() in BAG_SUFFIXES or (path.is_dir() and (path / "metadata.yaml").is_file())


def typestore() -> Any:
    from rosbags.typesys import Stores, get_typestore

    return get_typestore(Stores.ROS2_HUMBLE)


def _latest(path: Path, topic: str) -> Any:
    from rosbags.highlevel import AnyReader

    try:
        with AnyReader([path], default_typestore=typestore()) as reader:
            on_topic = [c for c in reader.connections if c.topic == topic]
            if not on_topic:
                topics = ", ".join(sorted({c.topic for c in reader.connections})) or "none"
                raise MapFormatError(f"{path}: the bag has no topic {topic} (its topics: {topics}).")
            if on_topic[0].msgtype != MAP_TYPE:
                raise MapFormatError(f"{path}: {topic} carries {on_topic[0].msgtype}, not {MAP_TYPE}.")
            latest = None
            for connection, _, raw in reader.messages(connections=on_topic):
                latest = (connection, raw)
            if latest is None:
                raise MapFormatError(f"{path}: the bag holds no message on {topic}.")
            return reader.deserialize(latest[1], latest[0].msgtype)
    except MapFormatError:
        raise
    except Exception as error:  # rosbags raises its own errors and others for damaged files
        raise MapFormatError(f"{path}: not a readable ROS 2 bag ({str(error).splitlines()[0]}).") from None


def cost_bytes(percent: np.ndarray) -> np.ndarray:
    """nav2's costmap values as published (0-100, -1) back to its cost bytes (0-255)."""
    costs = np.rint(1 + (percent.astype(np.float64) - 1) * 251 / 97).astype(np.int64)
    costs[percent == 0] = 0
    costs[percent == 99] = 253
    costs[percent == 100] = 254
    costs[percent < 0] = 255
    return costs


def load_bag(path: Path, topic: str = "/map", unknown_is_free: bool = False) -> BagMap:
    """The latest map on `topic` of the bag at `path`, in the map frame the message names."""
    path = Path(path)
    message = _latest(path, topic)
    info = message.info
    height, width = int(info.height), int(info.width)
    data = np.asarray(message.data, dtype=np.int64)
    if height * width == 0 or data.size != height * width:
        raise MapFormatError(f"{path}: the map on {topic} says {width}x{height} cells but holds {data.size} values.")
    values = np.flipud(data.reshape(height, width))
    origin = info.origin
    name = f"{path.stem if path.is_file() else path.name}{topic.replace('/', '-')}"
    resolution = float(info.resolution)
    if not (resolution > 0 and math.isfinite(resolution)):
        raise MapFormatError(
            f"{path}: the map on {topic} has a resolution of {resolution:g} m a cell; it must be positive."
        )
    pose = (
        float(origin.position.x),
        float(origin.position.y),
        yaw_of(origin.orientation.x, origin.orientation.y, origin.orientation.z, origin.orientation.w),
    )
    frame_id = message.header.frame_id or "map"
    if "costmap" in topic:
        costs = cost_bytes(values)
        if unknown_is_free:
            costs[costs == 255] = 0
        return BagMap(Grid(costs < 254, name, resolution, pose, frame_id), costs)
    free = (values >= 0) & (values < FREE_PERCENT)
    if unknown_is_free:
        free = (values < 0) | (values <= OCCUPIED_PERCENT)
    return BagMap(Grid(free, name, resolution, pose, frame_id))
