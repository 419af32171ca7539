"""Plain-text maps: one line per row, '#' obstacle, '.' free (the paper maps' format)."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from llmastar.errors import MapFormatError
from llmastar.grid.core import Grid, check_size
from llmastar.grid.files import read_text

FREE_CHAR = "."
BLOCKED_CHAR = "#"


def parse_text(text: str, source: str) -> np.ndarray:
    """Parse '#'/'.' rows into a free-space array; blank lines at either end are ignored."""
    rows = [line.rstrip("\r") for line in text.split("\n")]
    while rows and not rows[-1].strip():
        rows.pop()
    while rows and not rows[0].strip():
        rows.pop(0)
    if not rows:
        raise MapFormatError(f"{source}: the file has no map rows.")
    width = len(rows[0])
    check_size(len(rows), width, source)
    for i, row in enumerate(rows):
        if len(row) != width:
            raise MapFormatError(f"{source}: row {i} has {len(row)} characters but row 0 has {width} (ragged rows).")
        for j, char in enumerate(row):
            if char not in (FREE_CHAR, BLOCKED_CHAR):
                raise MapFormatError(
                    f"{source}: unknown character {char!r} at row {i}, column {j}; "
                    f"use '{FREE_CHAR}' for free and '{BLOCKED_CHAR}' for obstacles."
                )
    codes = np.frombuffer("".join(rows).encode("ascii"), dtype=np.uint8).reshape(len(rows), width)
    return codes == ord(FREE_CHAR)


def load_text(path: Path) -> Grid:
    return Grid(parse_text(read_text(path), str(path)), name=path.stem)


def format_text(grid: Grid) -> str:
    return "\n".join("".join(FREE_CHAR if free else BLOCKED_CHAR for free in row) for row in grid.free) + "\n"


def write_text(grid: Grid, path: Path) -> None:
    Path(path).write_text(format_text(grid), encoding="ascii")
