"""The compiled best-first search kernel shared by every A*-family planner.

One loop covers A* (g + h), Dijkstra (h weight 0), weighted A* (g + w*h), greedy best-first
(g weight 0) and the authors' ranking (|h(start) - h(n)| + h(n), Manhattan h, first-in first-out
ties). It is resumable: all state lives in arrays owned by the caller, so a time budget can be
checked between chunks without compiling a clock into the loop. numba caches the machine code on
disk, so compilation is paid once per installation, not once per command.
"""

from __future__ import annotations

import numpy as np
from numba import njit

UNSEEN, OPEN, CLOSED = 0, 1, 2
RUNNING, FOUND, EXHAUSTED, OUT_OF_EXPANSIONS = 0, 1, 2, 3
# counters[...] slots
HEAP_SIZE, EXPANDED, PUSHES, STATUS = 0, 1, 2, 3

SQRT2_MINUS_1 = np.sqrt(2.0) - 1.0


@njit(cache=True, nogil=True, inline="always")
def _heuristic(i: int, j: int, gi: int, gj: int, h_code: int) -> float:
    di = abs(i - gi)
    dj = abs(j - gj)
    if h_code == 1:
        return float(di + dj)
    if di > dj:
        return di + SQRT2_MINUS_1 * dj
    return dj + SQRT2_MINUS_1 * di


@njit(cache=True, nogil=True, inline="always")
def _less(k1: np.ndarray, k2: np.ndarray, a: int, b: int) -> bool:
    return k1[a] < k1[b] or (k1[a] == k1[b] and k2[a] < k2[b])


@njit(cache=True, nogil=True)
def _push(k1, k2, cells, counters, key1, key2, cell) -> None:
    pos = counters[HEAP_SIZE]
    counters[HEAP_SIZE] = pos + 1
    k1[pos] = key1
    k2[pos] = key2
    cells[pos] = cell
    while pos > 0:
        up = (pos - 1) >> 1
        if not _less(k1, k2, pos, up):
            break
        k1[pos], k1[up] = k1[up], k1[pos]
        k2[pos], k2[up] = k2[up], k2[pos]
        cells[pos], cells[up] = cells[up], cells[pos]
        pos = up


@njit(cache=True, nogil=True)
def _pop(k1, k2, cells, counters) -> int:
    top = cells[0]
    last = counters[HEAP_SIZE] - 1
    counters[HEAP_SIZE] = last
    k1[0] = k1[last]
    k2[0] = k2[last]
    cells[0] = cells[last]
    pos = 0
    while True:
        child = 2 * pos + 1
        if child >= last:
            break
        if child + 1 < last and _less(k1, k2, child + 1, child):
            child += 1
        if not _less(k1, k2, child, pos):
            break
        k1[pos], k1[child] = k1[child], k1[pos]
        k2[pos], k2[child] = k2[child], k2[pos]
        cells[pos], cells[child] = cells[child], cells[pos]
        pos = child
    return top


@njit(cache=True, nogil=True)
def start_search(free, start, goal, h_code, g_weight, h_weight, seed_ranking, g, parent, state, k1, k2, cells, counters):
    """Put the start on the open list."""
    width = free.shape[1]
    si, sj = start // width, start % width
    gi, gj = goal // width, goal % width
    g[start] = 0.0
    parent[start] = start
    state[start] = OPEN
    h = _heuristic(si, sj, gi, gj, h_code)
    if seed_ranking:
        _push(k1, k2, cells, counters, h, 0.0, start)
    else:
        _push(k1, k2, cells, counters, h_weight * h, h, start)
    counters[PUSHES] = 1


@njit(cache=True, nogil=True)
def advance(free, start, goal, moves, corner_cutting, diag_cost, h_code, g_weight, h_weight, seed_ranking,
            expansion_limit, g, parent, state, order, k1, k2, cells, counters) -> int:
    """Expand cells until the goal is closed, the open list is empty or `expansion_limit` is reached."""
    height, width = free.shape
    gi, gj = goal // width, goal % width
    h_start = _heuristic(start // width, start % width, gi, gj, 1)
    n_moves = moves.shape[0]
    while counters[HEAP_SIZE] > 0:
        if counters[EXPANDED] >= expansion_limit:
            return RUNNING
        cell = _pop(k1, k2, cells, counters)
        if state[cell] == CLOSED:
            continue  # a stale duplicate left behind by a cheaper re-push
        state[cell] = CLOSED
        order[counters[EXPANDED]] = cell
        counters[EXPANDED] += 1
        if cell == goal:
            return FOUND
        ci, cj = cell // width, cell % width
        for m in range(n_moves):
            di = moves[m, 0]
            dj = moves[m, 1]
            ni = ci + di
            nj = cj + dj
            if ni < 0 or nj < 0 or ni >= height or nj >= width or not free[ni, nj]:
                continue
            step = 1.0
            if di != 0 and dj != 0:
                side_a = free[ci + di, cj]
                side_b = free[ci, cj + dj]
                if corner_cutting:
                    if not (side_a or side_b):
                        continue
                elif not (side_a and side_b):
                    continue
                step = diag_cost
            nb = ni * width + nj
            if state[nb] == CLOSED:
                continue
            new_g = g[cell] + step
            if state[nb] == OPEN:
                if seed_ranking or new_g >= g[nb]:
                    continue
                g[nb] = new_g
                parent[nb] = cell
                if g_weight == 0.0:
                    continue  # the key does not depend on g: the queued entry stays right
            else:
                g[nb] = new_g
                parent[nb] = cell
                state[nb] = OPEN
            counters[PUSHES] += 1
            if seed_ranking:
                h_man = _heuristic(ni, nj, gi, gj, 1)
                _push(k1, k2, cells, counters, abs(h_start - h_man) + h_man, float(counters[PUSHES]), nb)
            else:
                h = _heuristic(ni, nj, gi, gj, h_code)
                _push(k1, k2, cells, counters, g_weight * new_g + h_weight * h, h, nb)
    return EXHAUSTED


@njit(cache=True, nogil=True)
def trace_path(parent, start, goal):
    """Cells from start to goal following parent links (flat indices)."""
    length = 1
    cell = goal
    while cell != start:
        cell = parent[cell]
        length += 1
    path = np.empty(length, dtype=np.int64)
    cell = goal
    for k in range(length - 1, -1, -1):
        path[k] = cell
        cell = parent[cell]
    return path
