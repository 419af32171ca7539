"""Reading user files safely: one clear sentence for a missing, huge or undecodable file."""

from __future__ import annotations

from pathlib import Path

from llmastar.errors import MapFormatError

#: A text map of the largest allowed size is about this big; anything larger is refused unread.
MAX_TEXT_BYTES = 80 * 1024 * 1024


def read_text(path: Path, max_bytes: int = MAX_TEXT_BYTES) -> str:
    """Return the file's text or raise MapFormatError naming the file and the problem."""
    path = Path(path)
    if not path.exists():
        raise MapFormatError(f"{path}: no such file.")
    if not path.is_file():
        raise MapFormatError(f"{path}: not a regular file.")
    size = path.stat().st_size
    if size > max_bytes:
        raise MapFormatError(f"{path}: the file is {size} bytes, more than the limit of {max_bytes}.")
    try:
        return path.read_bytes().decode("ascii")
    except UnicodeDecodeError as error:
        raise MapFormatError(f"{path}: not a text map (byte {error.start} is not ASCII).") from None
    except OSError as error:
        raise MapFormatError(f"{path}: cannot be read ({error.strerror}).") from None
