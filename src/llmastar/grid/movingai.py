"""MovingAI benchmark maps (.map) and scenarios (.scen).

MovingAI writes (x, y) = (column, row); this module is the only place that converts to (row, column).
Passable terrain: '.', 'G' (ground) and 'S' (swamp). Blocked: '@', 'O' (out of bounds), 'T' (trees)
and 'W' (water, which MovingAI only lets water units enter).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from llmastar.errors import MapFormatError
from llmastar.grid.core import Cell, Grid, check_size
from llmastar.grid.files import read_text

PASSABLE = frozenset(".GS")
BLOCKED = frozenset("@OTW")


def _header_value(line: str, key: str, source: str, line_no: int) -> str:
    parts = line.split()
    if len(parts) != 2 or parts[0].lower() != key:
        raise MapFormatError(f"{source}: line {line_no} should be '{key} <value>' but is {line[:40]!r}.")
    return parts[1]


def _header_int(line: str, key: str, source: str, line_no: int) -> int:
    value = _header_value(line, key, source, line_no)
    if not value.isdigit():
        raise MapFormatError(f"{source}: the {key} on line {line_no} is {value[:20]!r}, not a whole number.")
    return int(value)


def parse_movingai(text: str, source: str) -> np.ndarray:
    lines = text.replace("\r", "").split("\n")
    if len(lines) < 4:
        raise MapFormatError(f"{source}: a MovingAI map needs the four header lines 'type', 'height', 'width', 'map'.")
    _header_value(lines[0], "type", source, 1)
    height = _header_int(lines[1], "height", source, 2)
    width = _header_int(lines[2], "width", source, 3)
    if lines[3].strip().lower() != "map":
        raise MapFormatError(f"{source}: line 4 should be 'map' but is {lines[3][:40]!r}.")
    check_size(height, width, source)
    body = lines[4:]
    while body and not body[-1].strip():
        body.pop()
    if len(body) != height:
        raise MapFormatError(f"{source}: the header says {height} rows but the file has {len(body)}.")
    rows = body
    allowed = PASSABLE | BLOCKED
    for i, row in enumerate(rows):
        if len(row) != width:
            raise MapFormatError(f"{source}: map row {i} has {len(row)} characters, not the {width} the header says.")
        unknown = set(row) - allowed
        if unknown:
            char = sorted(unknown)[0]
            raise MapFormatError(
                f"{source}: unknown terrain {char!r} in map row {i} (column {row.index(char)}); "
                f"passable are {''.join(sorted(PASSABLE))}, blocked are {''.join(sorted(BLOCKED))}."
            )
    codes = np.frombuffer("".join(rows).encode("ascii"), dtype=np.uint8).reshape(height, width)
    return np.isin(codes, np.frombuffer("".join(sorted(PASSABLE)).encode("ascii"), dtype=np.uint8))


def load_movingai(path: Path) -> Grid:
    return Grid(parse_movingai(read_text(path), str(path)), name=path.stem)


def format_movingai(grid: Grid) -> str:
    rows = ("".join("." if free else "@" for free in row) for row in grid.free)
    return f"type octile\nheight {grid.height}\nwidth {grid.width}\nmap\n" + "\n".join(rows) + "\n"


def write_movingai(grid: Grid, path: Path) -> None:
    Path(path).write_text(format_movingai(grid), encoding="ascii")


@dataclass(frozen=True)
class Scenario:
    """One .scen line, already in (row, column)."""

    bucket: int
    map_name: str
    width: int
    height: int
    start: Cell
    goal: Cell
    optimal_length: float


def parse_scen(text: str, source: str) -> list[Scenario]:
    lines = text.replace("\r", "").split("\n")
    if not lines or lines[0].strip().lower() not in ("version 1", "version 1.0"):
        raise MapFormatError(f"{source}: a MovingAI scenario file must start with 'version 1'.")
    scenarios: list[Scenario] = []
    for line_no, line in enumerate(lines[1:], start=2):
        if not line.strip():
            continue
        fields = line.split("\t") if "\t" in line else line.split()
        if len(fields) != 9:
            raise MapFormatError(f"{source}: line {line_no} has {len(fields)} fields, not 9.")
        try:
            bucket, width, height, sx, sy, gx, gy = (int(fields[k]) for k in (0, 2, 3, 4, 5, 6, 7))
            optimal = float(fields[8])
        except ValueError:
            raise MapFormatError(f"{source}: line {line_no} has a field that is not a number.") from None
        if not math.isfinite(optimal) or optimal < 0:
            raise MapFormatError(f"{source}: line {line_no} has optimal length {fields[8]!r}.")
        scenarios.append(Scenario(bucket, fields[1], width, height, (sy, sx), (gy, gx), optimal))
    return scenarios


def load_scen(path: Path) -> list[Scenario]:
    return parse_scen(read_text(path), str(path))
