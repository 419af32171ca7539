"""The paper's self-adaptive environment value, l_theta(s) = V_theta(s), as a per-cell cost.

Our reading of Section III-B, which leaves the details open:
- the reward of a move s -> s' is the pixel-control reward, the mean absolute difference between the
  occupancy patches around s and s' (large where the surroundings change, near walls and openings),
  plus the initial reward layout the advisor gives at the start of a stage (cells to avoid cost +1,
  cells to prefer -1);
- V is learned by TD(0), V(s) <- V(s) + alpha (r + gamma V(s') - V(s)), over the valid moves of the
  stage's region (the box around the stage's start and sub-goal);
- a small value network V_theta (a one-hidden-layer MLP on the patch and the layout value, written
  with numpy: torch is only an optional extra) is fitted by minimising 1/2 (V(s) - V_theta(s))^2;
- V_theta is scaled to [0, weight] over the region, and the stage's A* ranks open cells by
  g + h + that cost (a learned preference among cells, not a change to move costs, so paths stay valid).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from llmastar.grid.core import Cell, Grid
from llmastar.planners.advisor import Region
from llmastar.search.motion import MotionModel

PATCH_RADIUS = 2
#: Regions larger than this are not learned (the value stays 0): the cost grows with the region.
MAX_REGION_CELLS = 96 * 96


@dataclass(frozen=True)
class ValueSettings:
    gamma: float = 0.9
    alpha: float = 0.5
    sweeps: int = 30
    hidden: int = 16
    fit_steps: int = 300
    learning_rate: float = 0.05
    weight: float = 2.0
    margin: int = 3


def occupancy_patches(grid: Grid) -> np.ndarray:
    """(H, W, k*k) blocked-cell patches around every cell; off the map counts as blocked."""
    r = PATCH_RADIUS
    blocked = np.pad(~grid.free, r, constant_values=True).astype(np.float64)
    size = 2 * r + 1
    windows = np.lib.stride_tricks.sliding_window_view(blocked, (size, size))
    return windows.reshape(grid.height, grid.width, size * size)


def layout_values(grid: Grid, regions: Sequence[Region]) -> np.ndarray:
    """Cost seed per cell: +1 in regions to avoid, -1 in regions to prefer (later regions win)."""
    values = np.zeros(grid.shape)
    for region in regions:
        top, bottom = max(region.top, 0), min(region.bottom, grid.height - 1)
        left, right = max(region.left, 0), min(region.right, grid.width - 1)
        if top <= bottom and left <= right:
            values[top:bottom + 1, left:right + 1] = -region.value
    return values


def stage_region(grid: Grid, a: Cell, b: Cell, margin: int) -> tuple[slice, slice]:
    return (slice(max(min(a[0], b[0]) - margin, 0), min(max(a[0], b[0]) + margin, grid.height - 1) + 1),
            slice(max(min(a[1], b[1]) - margin, 0), min(max(a[1], b[1]) + margin, grid.width - 1) + 1))


def td_values(grid: Grid, motion: MotionModel, rows: slice, cols: slice, patches: np.ndarray,
              seed_costs: np.ndarray, settings: ValueSettings) -> tuple[np.ndarray, np.ndarray]:
    """Tabular TD(0) over every valid move inside the region; returns (V, mask of cells learned)."""
    free = grid.free[rows, cols]
    height, width = free.shape
    values = np.zeros((height, width))
    sources, targets, rewards = [], [], []
    local_patches = patches[rows, cols]
    local_seed = seed_costs[rows, cols]
    for di, dj in motion.moves:
        for i, j in zip(*np.nonzero(free)):
            ni, nj = i + di, j + dj
            if 0 <= ni < height and 0 <= nj < width and free[ni, nj] and motion.is_valid_move(
                    grid, (rows.start + i, cols.start + j), (di, dj)):
                sources.append(i * width + j)
                targets.append(ni * width + nj)
                pixel = float(np.abs(local_patches[i, j] - local_patches[ni, nj]).mean())
                rewards.append(pixel + local_seed[ni, nj])
    if not sources:
        return values, free
    src, dst, reward = np.array(sources), np.array(targets), np.array(rewards)
    flat = values.reshape(-1)
    counts = np.bincount(src, minlength=flat.size).clip(min=1)
    for _ in range(settings.sweeps):
        td_error = reward + settings.gamma * flat[dst] - flat[src]
        flat += settings.alpha * np.bincount(src, weights=td_error, minlength=flat.size) / counts
    return values, free


def fit_value_network(features: np.ndarray, targets: np.ndarray, settings: ValueSettings,
                      rng: np.random.Generator) -> np.ndarray:
    """Fit V_theta to the TD values by gradient descent on 1/2 (V - V_theta)^2; returns V_theta(features)."""
    n, d = features.shape
    w1 = rng.normal(0.0, 1.0 / np.sqrt(d), (d, settings.hidden))
    b1 = np.zeros(settings.hidden)
    w2 = rng.normal(0.0, 1.0 / np.sqrt(settings.hidden), settings.hidden)
    b2 = float(targets.mean())
    for _ in range(settings.fit_steps):
        hidden = np.tanh(features @ w1 + b1)
        error = hidden @ w2 + b2 - targets
        grad_w2 = hidden.T @ error / n
        grad_hidden = np.outer(error, w2) * (1.0 - hidden ** 2)
        w1 -= settings.learning_rate * features.T @ grad_hidden / n
        b1 -= settings.learning_rate * grad_hidden.mean(axis=0)
        w2 -= settings.learning_rate * grad_w2
        b2 -= settings.learning_rate * float(error.mean())
    return np.tanh(features @ w1 + b1) @ w2 + b2


def environment_cost(grid: Grid, motion: MotionModel, a: Cell, b: Cell, regions: Sequence[Region],
                     settings: ValueSettings = ValueSettings(), seed: int = 0) -> np.ndarray:
    """V_theta(s) scaled to [0, weight] on the cells of the stage's region, 0 elsewhere."""
    cost = np.zeros(grid.shape)
    rows, cols = stage_region(grid, a, b, settings.margin)
    if (rows.stop - rows.start) * (cols.stop - cols.start) > MAX_REGION_CELLS:
        return cost
    patches = occupancy_patches(grid)
    seed_costs = layout_values(grid, regions)
    values, learned = td_values(grid, motion, rows, cols, patches, seed_costs, settings)
    if not learned.any():
        return cost
    features = np.concatenate([patches[rows, cols][learned], seed_costs[rows, cols][learned][:, None]], axis=1)
    fitted = fit_value_network(features, values[learned], settings, np.random.default_rng(seed))
    spread = float(fitted.max() - fitted.min())
    scaled = (fitted - fitted.min()) / spread if spread > 1e-12 else np.zeros_like(fitted)
    region = cost[rows, cols]
    region[learned] = settings.weight * scaled
    return cost
