"""Write a generated block into BENCHMARKS.md (or README.md) between two HTML comment markers, keeping the
rest. Every block starts with the command that wrote it and the date, so a reader can run it again and a
test can check that the command still exists (tests/test_docs_blocks.py)."""

from __future__ import annotations

import datetime
import re
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
BENCHMARKS = ROOT / "BENCHMARKS.md"


def this_command() -> str:
    """The command line that is running, as a reader in the repository root would type it."""
    script = Path(sys.argv[0]).resolve()
    shown = script.relative_to(ROOT) if script.is_relative_to(ROOT) else script
    return " ".join([".venv/bin/python", str(shown), *sys.argv[1:]])


def stamp(command: str | None = None) -> str:
    """The block's first line: what wrote it, and when."""
    return f"Written by `{command or this_command()}` on {datetime.date.today().isoformat()}."


def nested(text: str) -> str:
    """A block sits under a question's section and a topic's: its own headings start at level 4."""
    return re.sub(r"(?m)^(#{1,3}) ", lambda match: "#" * min(len(match.group(1)) + 1, 4) + " ", text)


def write_block(name: str, text: str, path: Path = BENCHMARKS, command: str | None = None) -> None:
    start, end = f"<!-- {name}:start -->", f"<!-- {name}:end -->"
    text = nested(text)
    current = path.read_text() if path.exists() else ""
    block = f"{start}\n{stamp(command)}\n\n{text.rstrip()}\n{end}"
    if start in current and end in current:
        before, _, rest = current.partition(start)
        _, _, after = rest.partition(end)
        path.write_text(before + block + after)
    else:
        path.write_text(current.rstrip() + "\n\n" + block + "\n")
