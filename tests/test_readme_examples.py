"""README's Python examples are run as a reader would copy them: each fenced Python block runs in a fresh
interpreter, and the output each `print(...)  # comment` states is what it prints (`...` stands for any text).
So a README that drifts from the code fails here, not in a user's hands."""

from __future__ import annotations

import fnmatch
import re
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
BLOCK = re.compile(r"```python\n(.*?)```", re.S)
#: A print whose line ends with the output it states.
STATED = re.compile(r"^\s*print\(.*\)\s+#\s*(.+?)\s*$")

#: The blocks load the embedded model.
pytestmark = pytest.mark.slow


def blocks() -> list[str]:
    return BLOCK.findall((ROOT / "README.md").read_text(encoding="utf-8"))


def stated(block: str) -> list[str]:
    return [m.group(1) for line in block.splitlines() if (m := STATED.match(line))]


def test_readme_has_python_examples_that_state_their_output():
    assert blocks() and all(stated(block) for block in blocks())


@pytest.mark.parametrize("index", range(len(blocks())))
def test_each_readme_python_block_prints_what_its_comments_say(index):
    block = blocks()[index]
    done = subprocess.run([sys.executable, "-c", block], cwd=ROOT, capture_output=True, text=True, timeout=600)
    assert done.returncode == 0, done.stderr
    printed = done.stdout.splitlines()
    expected = stated(block)
    assert len(printed) == len(expected), printed
    for line, says in zip(printed, expected):
        assert fnmatch.fnmatchcase(line, says.replace("...", "*")), f"printed {line!r}, README says {says!r}"
