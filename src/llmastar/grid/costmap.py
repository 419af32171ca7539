"""A robot with a size on a map: obstacles inflated by its radius, and a costmap of per-cell traversal costs.

nav2's conventions, with the choices they leave open written here:
- Distances are from cell centre to the nearest obstacle cell's centre (scipy's exact Euclidean distance
  transform), in the map's unit: metres when the map carries a resolution (ROS yaml), else cells. The
  map's edge is not an obstacle (nav2 inflates from obstacles only).
- The footprint: a free cell within `radius` of an obstacle (distance <= radius) is one the robot's centre
  cannot be in; it is blocked for every planner and drawn apart from the obstacles.
- Costs are nav2's bytes: 0 free, 1-253 a cost, 254 lethal, 255 unknown (blocked, as this project reads
  unknown ROS cells). From the map they follow nav2's inflation layer: 252 * exp(-scaling * (d - radius))
  for radius < d <= inflation_radius, else 0. A move's cost is its length times the mean over its two cells
  of 1 + weight * cost / 252 (nav2's Smac 2D planner charges length * (1 + weight * cost / 252) for the
  cell entered, weight being its cost_travel_multiplier, default 2; the mean keeps the cost the same both
  ways, which searches from the goal, D* Lite and the oracle's distances rely on). Every multiplier is at
  least 1, so the octile (or Manhattan) heuristic stays a lower bound and A* stays optimal.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np
from scipy.ndimage import distance_transform_edt

from llmastar.errors import MapFormatError
from llmastar.grid.core import Grid
from llmastar.grid.image import read_levels

LETHAL, UNKNOWN, MAX_COST = 254, 255, 253
#: nav2's inflation decay runs from this cost at the footprint's edge.
INSCRIBED_DECAY = 252.0


def length_text(value: float, unit: str) -> str:
    """A length as messages write it: '1 cell', '2.5 cells', '0.3 m'."""
    if unit == "cells":
        return f"{value:g} cell" + ("" if value == 1 else "s")
    return f"{value:g} {unit}"


def clearance(free: np.ndarray) -> np.ndarray:
    """Each cell's distance in cells to the nearest obstacle cell's centre (0 on obstacles, inf with none)."""
    if free.all():
        return np.full(free.shape, np.inf)
    return np.asarray(distance_transform_edt(free), dtype=np.float64)


@dataclass(frozen=True, eq=False)
class Costmap:
    """What the footprint and the costs make of a map: the cells only the footprint blocks, the nav2 cost of
    every cell and the move-cost multipliers they give (None when every move costs its length)."""

    inflated: np.ndarray
    costs: np.ndarray
    multipliers: np.ndarray | None
    #: How it was made, in words (for results and figures).
    source: str
    #: The map's unit for distances: 'm' or 'cells'.
    unit: str
    #: Every cell's distance to the nearest obstacle of the map, in `unit`.
    clearance: np.ndarray
    #: The map as given, before the footprint: what a transcript keeps, so a replay makes this costmap again.
    map: Grid

    def describe(self) -> dict[str, object]:
        """What results record of it."""
        return {
            "source": self.source,
            "inflated_cells": int(self.inflated.sum()),
            "unit": self.unit,
            "costs": self.multipliers is not None,
        }


def read_costmap(path: Path, shape: tuple[int, int]) -> np.ndarray:
    """A costmap image (PGM, PNG, ...) whose gray values are nav2 costs; it must have the map's size."""
    values = read_levels(Path(path))
    if values.shape != shape:
        raise MapFormatError(
            f"{path}: the costmap is {values.shape[0]}x{values.shape[1]} but the map is {shape[0]}x{shape[1]}."
        )
    check_costs(values, str(path))
    return values


def check_costs(costs: np.ndarray, source: str) -> None:
    """Costs are nav2 bytes, 0 to 255; anything else is one sentence."""
    bad = costs[(costs < 0) | (costs > UNKNOWN)]
    if bad.size:
        raise MapFormatError(f"{source}: costs must be 0 to 255 (nav2's bytes), not {int(bad[0])}.")


def inflation_costs(distance: np.ndarray, radius: float, inflation_radius: float, scaling: float) -> np.ndarray:
    """nav2's inflation layer: the cost of each cell at `distance` from the nearest obstacle."""
    costs = np.zeros(distance.shape, dtype=np.int64)
    ring = (distance > radius) & (distance <= inflation_radius)
    costs[ring] = np.floor(INSCRIBED_DECAY * np.exp(-scaling * (distance[ring] - radius))).astype(np.int64)
    costs[distance <= radius] = MAX_COST
    costs[distance == 0] = LETHAL
    return costs


@dataclass(frozen=True)
class RobotMap:
    """The grid a robot of this size plans on, and its costmap."""

    grid: Grid
    costmap: Costmap


def robot_map(
    grid: Grid,
    radius: float = 0.0,
    inflation_radius: float | None = None,
    scaling: float = 3.0,
    weight: float = 2.0,
    costmap_file: Path | None = None,
    costs: np.ndarray | None = None,
) -> RobotMap:
    """The map as a robot of `radius` sees it, with costs from a costmap image, an array of nav2 costs of
    the map's shape (`costs`, for Python users) or nav2's inflation rule. Lengths are in the map's unit
    (metres when it has a resolution, else cells)."""
    scale = grid.resolution or 1.0
    unit = "m" if grid.resolution else "cells"
    free = np.array(grid.free, copy=True)
    source = []
    if costmap_file is not None:
        costs = read_costmap(costmap_file, grid.shape)
        source.append(f"costmap {Path(costmap_file).name}")
    elif costs is not None:
        costs = np.asarray(costs, dtype=np.int64)
        if costs.shape != grid.shape:
            raise MapFormatError(f"the costs are {costs.shape} but the map is {grid.shape}.")
        check_costs(costs, "the costs")
        source.append("given costs")
    else:
        costs = np.zeros(grid.shape, dtype=np.int64)
    free &= costs < LETHAL
    distance = clearance(free) * scale
    inflated = free & (distance <= radius)
    if radius > 0:
        source.append(f"radius {length_text(radius, unit)}")
    if inflation_radius is not None:
        costs = inflation_costs(distance, radius, inflation_radius, scaling)
        source.append(f"inflation to {length_text(inflation_radius, unit)}, scaling {scaling:g}")
    robot_free = free & ~inflated
    multipliers = None
    if (costs[robot_free] > 0).any():
        multipliers = 1.0 + weight * np.minimum(costs, MAX_COST) / INSCRIBED_DECAY
        multipliers[~robot_free] = 1.0  # never entered; 1 keeps the arrays finite
    name = grid.name if radius <= 0 else f"{grid.name} (radius {length_text(radius, unit)})"
    costmap = Costmap(inflated, costs, multipliers, ", ".join(source) or "none", unit, distance, grid)
    return RobotMap(replace(grid, free=robot_free, name=name), costmap)
