"""The seed paper's nine maps (Aisle, Canyon, Double Door at 16, 24 and 32 cells), with its starts and goals.

Each map is its obstacle rectangles (inclusive row range, inclusive column range), minus listed
openings, plus listed extra blocked cells: the grids the authors' search code actually used.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from llmastar.grid.core import Cell, Grid

Rect = tuple[int, int, int, int]  # i0, i1, j0, j1, all inclusive


@dataclass(frozen=True)
class PaperMap:
    name: str
    size: int
    start: Cell
    goal: Cell
    rectangles: tuple[Rect, ...]
    openings: tuple[Cell, ...] = ()
    extra_blocked: tuple[Rect, ...] = ()

    def grid(self) -> Grid:
        free = np.ones((self.size, self.size), dtype=bool)
        for i0, i1, j0, j1 in self.rectangles + self.extra_blocked:
            free[i0 : i1 + 1, j0 : j1 + 1] = False
        for i, j in self.openings:
            free[i, j] = True
        return Grid(free, name=self.name)


PAPER_MAPS: dict[str, PaperMap] = {
    m.name: m
    for m in (
        PaperMap("aisle-16", 16, (1, 13), (14, 1), ((0, 8, 7, 9), (12, 15, 7, 9))),
        # The authors' grid also blocks column 5 in rows 12-15, which their rectangles omit.
        PaperMap(
            "canyon-16",
            16,
            (2, 10),
            (11, 1),
            ((0, 8, 0, 9), (0, 8, 12, 15), (12, 15, 0, 3), (12, 15, 6, 15)),
            extra_blocked=((12, 15, 5, 5),),
        ),
        PaperMap(
            "double-door-16",
            16,
            (1, 15),
            (14, 1),
            ((0, 12, 0, 4), (0, 10, 5, 10), (15, 15, 5, 9), (13, 15, 10, 15)),
            openings=((13, 10),),
        ),
        PaperMap("aisle-24", 24, (1, 22), (21, 2), ((0, 15, 9, 13), (19, 23, 9, 13))),
        PaperMap(
            "canyon-24",
            24,
            (2, 17),
            (15, 2),
            ((0, 11, 0, 15), (0, 11, 19, 23), (16, 23, 0, 4), (16, 23, 8, 23)),
        ),
        PaperMap(
            "double-door-24",
            24,
            (1, 22),
            (19, 1),
            ((0, 17, 0, 7), (0, 15, 8, 16), (21, 23, 7, 15), (18, 23, 16, 23)),
            openings=((18, 16),),
        ),
        PaperMap("aisle-32", 32, (1, 30), (29, 2), ((0, 22, 13, 18), (26, 31, 13, 18))),
        PaperMap(
            "canyon-32",
            32,
            (3, 23),
            (21, 1),
            ((0, 15, 0, 21), (0, 15, 25, 31), (22, 31, 0, 6), (22, 31, 10, 31)),
        ),
        PaperMap(
            "double-door-32",
            32,
            (1, 29),
            (28, 1),
            ((0, 26, 0, 10), (0, 20, 11, 21), (30, 31, 10, 21), (23, 31, 21, 31)),
            openings=((23, 21),),
        ),
    )
}
