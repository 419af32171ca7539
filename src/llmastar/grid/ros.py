"""ROS map_server maps: a YAML file naming an image (usually PGM) with occupancy thresholds.

Follows map_server's trinary interpretation: with negate 0, occupancy p = (255 - value) / 255;
p > occupied_thresh is an obstacle, p < free_thresh is free, anything between is unknown.
Unknown cells are blocked unless the caller asks otherwise: a robot should not plan through them.
'scale' mode reads the same way for a yes/no grid; 'raw' mode (values are occupancy numbers) is refused.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np
import yaml

from llmastar.errors import MapFormatError
from llmastar.grid.core import Grid
from llmastar.grid.files import read_text
from llmastar.grid.image import read_gray

MAX_YAML_BYTES = 64 * 1024


@dataclass(frozen=True)
class RosMapInfo:
    """The metadata a robot needs to turn cells back into metres."""

    image: Path
    resolution: float
    origin: tuple[float, float, float]
    occupied_thresh: float
    free_thresh: float
    negate: bool


def _number(meta: dict, key: str, source: str, default: float | None = None) -> float:
    value = meta.get(key, default)
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise MapFormatError(f"{source}: '{key}' must be a number, not {value!r}.")
    return float(value)


def read_ros_info(path: Path) -> RosMapInfo:
    path = Path(path)
    source = str(path)
    try:
        meta = yaml.safe_load(read_text(path, MAX_YAML_BYTES))
    except yaml.YAMLError as error:
        raise MapFormatError(f"{source}: not valid YAML ({str(error).splitlines()[0]}).") from None
    if not isinstance(meta, dict):
        raise MapFormatError(f"{source}: a ROS map file must be a YAML mapping with an 'image' key.")
    image = meta.get("image")
    if not isinstance(image, str) or not image:
        raise MapFormatError(f"{source}: the 'image' key is missing or not a file name.")
    occupied = _number(meta, "occupied_thresh", source, 0.65)
    free = _number(meta, "free_thresh", source, 0.196)
    if not 0.0 <= free <= occupied <= 1.0:
        raise MapFormatError(f"{source}: thresholds need 0 <= free_thresh <= occupied_thresh <= 1.")
    negate = meta.get("negate", 0)
    if negate not in (0, 1, True, False):
        raise MapFormatError(f"{source}: 'negate' must be 0 or 1, not {negate!r}.")
    mode = meta.get("mode", "trinary")
    if mode not in ("trinary", "scale"):
        raise MapFormatError(f"{source}: map mode {mode!r} is not supported; use 'trinary' or 'scale'.")
    origin = meta.get("origin", [0.0, 0.0, 0.0])
    if not isinstance(origin, list) or len(origin) != 3:
        raise MapFormatError(f"{source}: 'origin' must be a list [x, y, yaw].")
    image_path = Path(image) if Path(image).is_absolute() else path.parent / image
    resolution = _number(meta, "resolution", source, 0.05)
    if not resolution > 0:
        raise MapFormatError(f"{source}: 'resolution' must be positive (metres a cell), not {resolution:g}.")
    return RosMapInfo(
        image=image_path,
        resolution=resolution,
        origin=(float(origin[0]), float(origin[1]), float(origin[2])),
        occupied_thresh=occupied,
        free_thresh=free,
        negate=bool(negate),
    )


def load_ros(path: Path, unknown_is_free: bool = False) -> Grid:
    info = read_ros_info(path)
    if not info.image.is_file():
        raise MapFormatError(f"{path}: its image {info.image} does not exist.")
    gray = read_gray(info.image).astype(np.float64)
    occupancy = gray / 255.0 if info.negate else (255.0 - gray) / 255.0
    free = occupancy < info.free_thresh
    if unknown_is_free:
        free = occupancy <= info.occupied_thresh
    return Grid(free, name=Path(path).stem, resolution=info.resolution, origin=info.origin)
