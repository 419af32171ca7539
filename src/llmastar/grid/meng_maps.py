"""Maps made the way Meng et al. built their data set: 50x30, one to four horizontal and one to four
vertical wall segments, and ten start/goal pairs per map whose straight line is blocked. Seeded.

A pair must be connected under the default motion model (8-connected, no corner cutting): a diagonal there
needs both orthogonal neighbours free, so it connects exactly what 4-connected moves connect, and the
components of scipy's 4-connected labelling decide it."""

from __future__ import annotations

import functools

import numpy as np
from scipy import ndimage

from llmastar.grid.core import Cell, Grid

WIDTH, HEIGHT = 50, 30
PAIRS_PER_MAP = 10


def _line_blocked(free: np.ndarray, a: Cell, b: Cell) -> bool:
    steps = max(abs(a[0] - b[0]), abs(a[1] - b[1])) * 2 + 1
    rows = np.rint(np.linspace(a[0], b[0], steps)).astype(int)
    cols = np.rint(np.linspace(a[1], b[1], steps)).astype(int)
    return not free[rows, cols].all()


@functools.lru_cache(maxsize=64)
def meng_map(seed: int, index: int) -> tuple[Grid, tuple[tuple[Cell, Cell], ...]]:
    """Map `index` of the set made from `seed`, with its start/goal pairs (each one reachable)."""
    rng = np.random.default_rng([seed, index])
    while True:
        free = np.ones((HEIGHT, WIDTH), dtype=bool)
        for _ in range(int(rng.integers(1, 5))):  # horizontal segments
            row, length = int(rng.integers(3, HEIGHT - 3)), int(rng.integers(WIDTH // 4, WIDTH * 3 // 4))
            left = int(rng.integers(0, WIDTH - length))
            free[row, left : left + length] = False
        for _ in range(int(rng.integers(1, 5))):  # vertical segments
            col, length = int(rng.integers(3, WIDTH - 3)), int(rng.integers(HEIGHT // 4, HEIGHT * 3 // 4))
            top = int(rng.integers(0, HEIGHT - length))
            free[top : top + length, col] = False
        grid = Grid(free, f"meng-{seed}-{index}")
        components, _ = ndimage.label(free)
        pairs: list[tuple[Cell, Cell]] = []
        for _ in range(2000):
            a = (int(rng.integers(HEIGHT)), int(rng.integers(WIDTH)))
            b = (int(rng.integers(HEIGHT)), int(rng.integers(WIDTH)))
            if a == b or not (free[a] and free[b]) or not _line_blocked(free, a, b):
                continue
            if components[a] == components[b]:
                pairs.append((a, b))
                if len(pairs) == PAIRS_PER_MAP:
                    return grid, tuple(pairs)
