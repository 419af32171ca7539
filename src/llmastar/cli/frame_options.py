"""The options that put `plan` in a robot's stack, declared once: start and goal as poses in the map frame,
the topic of a ROS 2 bag's map, line-of-sight smoothing, and where the path goes (JSON, CSV or a bag).
The command receives them as one `FrameQuery`."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Annotated, Any, Optional

import typer

from llmastar.cli.grouped_options import grouped
from llmastar.grid.frame import Pose, parse_pose


@dataclass(frozen=True)
class FrameQuery:
    start_pose: Pose | None = None
    goal_pose: Pose | None = None
    map_topic: str | None = None
    smooth: bool = False
    path_out: Path | None = None
    #: The goal pose's yaw when one was given ('X,Y,YAW'): the path's last pose faces it, as nav2's do.
    goal_yaw: float | None = None


_POSE = "'X,Y[,YAW]' in the map frame: metres where the map has a resolution (ROS), else cells; y up, as ROS."
_FLAGS: dict[str, tuple[Any, Any]] = {
    "start_pose": (None, Annotated[Optional[str], typer.Option(help=f"Start pose {_POSE}")]),
    "goal_pose": (None, Annotated[Optional[str], typer.Option(help=f"Goal pose {_POSE}")]),
    "map_topic": (
        None,
        Annotated[
            Optional[str],
            typer.Option(help="A ROS 2 bag's topic holding the map (default /map); a costmap topic is read as costs."),
        ],
    ),
    "smooth": (
        False,
        Annotated[
            bool,
            typer.Option(help="Shortcut the path by line of sight (footprint and costmap kept); both lengths shown."),
        ],
    ),
    "path_out": (
        None,
        Annotated[
            Optional[Path],
            typer.Option(help="Write the path's poses: .json, .csv, else a ROS 2 bag folder with a nav_msgs/Path."),
        ],
    ),
}


def goal_yaw(text: str | None) -> float | None:
    return parse_pose(text, "--goal-pose").yaw if text and text.count(",") == 2 else None


def frame_options() -> Callable[[Callable[..., Any]], Callable[..., Any]]:
    """Add the options to a Typer command, which receives them as `frame: FrameQuery`."""

    def collect(values: dict[str, Any]) -> FrameQuery:
        from llmastar.cli.errors import user_errors

        with user_errors():
            return FrameQuery(
                parse_pose(values["start_pose"], "--start-pose") if values["start_pose"] else None,
                parse_pose(values["goal_pose"], "--goal-pose") if values["goal_pose"] else None,
                values["map_topic"],
                values["smooth"],
                values["path_out"],
                goal_yaw(values["goal_pose"]),
            )

    def decorate(command: Callable[..., Any]) -> Callable[..., Any]:
        return grouped(command, "frame", _FLAGS, collect)

    return decorate
