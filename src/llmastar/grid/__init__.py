"""Occupancy grids: the immutable Grid, file loaders and writers, and the built-in paper maps."""

from llmastar.grid.core import Cell, Grid
from llmastar.grid.load import MapSpec, load_map

__all__ = ["Cell", "Grid", "MapSpec", "load_map"]
