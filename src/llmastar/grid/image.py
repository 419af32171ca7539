"""Image maps (PNG, PGM, BMP, JPEG, ...): bright pixels are free, dark pixels are obstacles."""

from __future__ import annotations

from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

import numpy as np
from PIL import Image, UnidentifiedImageError

from llmastar.errors import MapFormatError
from llmastar.grid.core import Grid, check_size

IMAGE_SUFFIXES = frozenset({".png", ".pgm", ".ppm", ".pbm", ".bmp", ".jpg", ".jpeg", ".gif", ".tif", ".tiff", ".webp"})


@contextmanager
def _opened(path: Path) -> Iterator[Image.Image]:
    """The image at `path`, its size checked before any pixel is decoded; a missing or unreadable file is one
    sentence (MapFormatError) naming it."""
    if not path.is_file():
        raise MapFormatError(f"{path}: no such image file.")
    try:
        with Image.open(path) as image:
            width, height = image.size
            check_size(height, width, str(path))
            yield image
    except MapFormatError:
        raise
    except (UnidentifiedImageError, OSError, ValueError, Image.DecompressionBombError) as error:
        raise MapFormatError(f"{path}: not a readable image ({error}).") from None


def read_gray(path: Path) -> np.ndarray:
    """Decode an image to 8-bit gray levels, checking its size before decoding the pixels."""
    path = Path(path)
    with _opened(path) as image:
        if image.mode in ("RGBA", "LA") or "transparency" in image.info:
            # Transparent pixels carry no colour: treat them as unknown (mid gray), not as free.
            rgba = image.convert("RGBA")
            gray = np.asarray(rgba.convert("L"), dtype=np.uint8).copy()
            gray[np.asarray(rgba)[:, :, 3] == 0] = 128
            return gray
        return np.asarray(image.convert("L"), dtype=np.uint8)


def read_levels(path: Path) -> np.ndarray:
    """A one-channel image's values as they are stored (8 or 16 bits or more; no conversion), for images whose
    values are numbers rather than shades, such as costmaps."""
    path = Path(path)
    with _opened(path) as image:
        if image.mode not in ("L", "I", "I;16", "I;16B", "I;16L"):
            raise MapFormatError(f"{path}: a costmap must be a one-channel gray image, not mode {image.mode}.")
        return np.asarray(image).astype(np.int64)


def load_image(path: Path, threshold: int = 128, invert: bool = False) -> Grid:
    """Pixels at or above `threshold` (0-255) are free; `invert` flips that for dark-is-free images."""
    if not 0 <= threshold <= 255:
        raise MapFormatError(f"{path}: the image threshold must be between 0 and 255, not {threshold}.")
    gray = read_gray(path)
    free = gray >= threshold
    return Grid(~free if invert else free, name=Path(path).stem)


def write_image(grid: Grid, path: Path) -> None:
    Image.fromarray(np.where(grid.free, 255, 0).astype(np.uint8), mode="L").save(path)
