"""`llmastar bench advice` on the nine paper maps, three seeds per accuracy; writes its table into
BENCHMARKS.md between the advice-curve markers.

    .venv/bin/python benchmarks/advice_curve.py
"""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

from markers import write_block

ROOT = Path(__file__).resolve().parents[1]
OUT = ROOT / "results" / "advice"


def main() -> None:
    subprocess.run([sys.executable, "-m", "llmastar.cli", "bench", "advice", "--out", str(OUT), "--no-progress"],
                   check=True, cwd=ROOT, stdout=subprocess.DEVNULL)
    table = (OUT / "table.md").read_text().split("\n", 2)[2]  # without the "# advice suite" title
    write_block("advice-curve", table)
    print(table)


if __name__ == "__main__":
    main()
