"""Where a grid sits in a robot's map frame, with ROS's conventions, so cells become poses in metres and back.

ROS (map_server, nav_msgs/OccupancyGrid): the origin is the pose of the lower-left corner of the map's bottom row
of cells; x runs along a row, y up the rows; a cell's pose is its centre. Our grids keep row 0 at the top (as an
image is drawn), so row r is the (height - 1 - r)-th row from the bottom. A map without a frame (text, MovingAI,
an image) has the identity frame in cells: resolution 1, origin (0, 0, 0)."""

from __future__ import annotations

import math
from dataclasses import dataclass

from llmastar.errors import InputError

Cell = tuple[int, int]


@dataclass(frozen=True)
class Pose:
    """A pose in the map frame: metres (cells on a map without a resolution) and a yaw in radians."""

    x: float
    y: float
    yaw: float = 0.0


@dataclass(frozen=True)
class MapFrame:
    resolution: float = 1.0
    origin: tuple[float, float, float] = (0.0, 0.0, 0.0)
    frame_id: str = "map"

    def describe(self) -> dict[str, object]:
        """What records and the page say of the frame."""
        return {"frame_id": self.frame_id, "resolution": self.resolution, "origin": list(self.origin)}

    def pose_of(self, cell: Cell, height: int, yaw: float = 0.0) -> Pose:
        """The centre of `cell` in the map frame."""
        local_x = (cell[1] + 0.5) * self.resolution
        local_y = (height - 1 - cell[0] + 0.5) * self.resolution
        x0, y0, theta = self.origin
        return Pose(
            x0 + math.cos(theta) * local_x - math.sin(theta) * local_y,
            y0 + math.sin(theta) * local_x + math.cos(theta) * local_y,
            yaw,
        )

    def cell_of(self, x: float, y: float, height: int) -> Cell:
        """The cell whose square holds (x, y); it may lie off the map (the caller checks)."""
        x0, y0, theta = self.origin
        dx, dy = x - x0, y - y0
        local_x = math.cos(theta) * dx + math.sin(theta) * dy
        local_y = -math.sin(theta) * dx + math.cos(theta) * dy
        across, up = local_x / self.resolution, local_y / self.resolution
        if not (math.isfinite(across) and math.isfinite(up)):
            return (-1, -1)  # a pose at no finite place is off every map
        return (height - 1 - math.floor(up), math.floor(across))

    def poses(self, path: list[Cell], height: int) -> list[Pose]:
        """The path as poses, each facing the next cell (the last keeps the previous heading), as nav2 hands
        a path to its controller."""
        centres = [self.pose_of(cell, height) for cell in path]
        posed: list[Pose] = []
        for i, centre in enumerate(centres):
            ahead = centres[i + 1] if i + 1 < len(centres) else None
            if ahead is not None:
                yaw = math.atan2(ahead.y - centre.y, ahead.x - centre.x)
            else:
                yaw = posed[-1].yaw if posed else 0.0
            posed.append(Pose(centre.x, centre.y, yaw))
        return posed


def yaw_of(x: float, y: float, z: float, w: float) -> float:
    """The yaw (rotation about z) of a quaternion, as ROS messages carry a pose's orientation."""
    return math.atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z))


def quaternion_of(yaw: float) -> tuple[float, float, float, float]:
    """The quaternion (x, y, z, w) of a rotation by `yaw` about z."""
    return (0.0, 0.0, math.sin(yaw / 2), math.cos(yaw / 2))


def parse_pose(text: str, flag: str) -> Pose:
    """'X,Y' or 'X,Y,YAW' (metres, radians), refused in one sentence naming the flag."""
    parts = [part.strip() for part in text.split(",")]
    try:
        numbers = [float(part) for part in parts]
    except ValueError:
        numbers = []
    if len(numbers) not in (2, 3) or not all(math.isfinite(n) for n in numbers):
        raise InputError(f"{flag} must be 'X,Y' or 'X,Y,YAW' in the map frame (metres, radians), not '{text}'.")
    return Pose(*numbers)
