"""The Grid: an immutable boolean occupancy array (True = free), indexed (row, column)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from llmastar.errors import InputError, MapFormatError
from llmastar.grid.frame import MapFrame

Cell = tuple[int, int]

#: Larger maps are refused before any allocation: a hostile header must not exhaust memory.
MAX_SIDE = 16384
MAX_CELLS = 1 << 26


def cell_text(cell: Cell) -> str:
    """A cell as every prompt and message writes it: (row, column)."""
    return f"({cell[0]}, {cell[1]})"


def parse_cell(text: str, what: str) -> Cell:
    """'I,J' (row, column) as a cell; `what` names the value in the error sentence."""
    parts = text.replace(" ", "").split(",")
    if len(parts) != 2 or not all(p.lstrip("-").isdigit() for p in parts):
        raise InputError(f"{what} must be 'I,J' (row, column), for example 3,4; got '{text}'.")
    return int(parts[0]), int(parts[1])


def check_size(height: int, width: int, source: str) -> None:
    """Refuse empty or absurd sizes with one sentence naming the source."""
    if height <= 0 or width <= 0:
        raise MapFormatError(f"{source}: the map has no cells (height {height}, width {width}).")
    if height > MAX_SIDE or width > MAX_SIDE or height * width > MAX_CELLS:
        raise MapFormatError(
            f"{source}: a {height}x{width} map is larger than the limit of {MAX_SIDE} per side and {MAX_CELLS} cells."
        )


@dataclass(frozen=True, eq=False)
class Grid:
    """Free space of a map; the array is copied and made read-only so nobody can mutate it."""

    free: np.ndarray
    name: str = "grid"
    #: Metres per cell when the map says (ROS map_server yaml); lengths a user gives are then in metres.
    resolution: float | None = None
    #: The pose (x, y, yaw) of the bottom row's lower-left corner in the map frame (ROS's origin), and its name.
    origin: tuple[float, float, float] = (0.0, 0.0, 0.0)
    frame_id: str = "map"

    @property
    def frame(self) -> MapFrame:
        """The map frame: metres where the map has a resolution, else cells (resolution 1)."""
        return MapFrame(self.resolution or 1.0, self.origin, self.frame_id)

    def __post_init__(self) -> None:
        array = np.array(self.free, dtype=bool, copy=True)
        if array.ndim != 2:
            raise MapFormatError(f"{self.name}: a grid must be two-dimensional, not {array.ndim}-dimensional.")
        check_size(array.shape[0], array.shape[1], self.name)
        array.setflags(write=False)
        object.__setattr__(self, "free", array)

    @property
    def height(self) -> int:
        return int(self.free.shape[0])

    @property
    def width(self) -> int:
        return int(self.free.shape[1])

    @property
    def shape(self) -> tuple[int, int]:
        return (self.height, self.width)

    def in_bounds(self, cell: Cell) -> bool:
        return 0 <= cell[0] < self.height and 0 <= cell[1] < self.width

    def is_free(self, cell: Cell) -> bool:
        """True when the cell is on the map and not an obstacle."""
        return self.in_bounds(cell) and bool(self.free[cell[0], cell[1]])

    def free_count(self) -> int:
        return int(self.free.sum())

    def __eq__(self, other: object) -> bool:
        return isinstance(other, Grid) and np.array_equal(self.free, other.free)

    def __hash__(self) -> int:
        return hash((self.shape, self.free.tobytes()))
