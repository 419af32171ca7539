"""Compare two bench results.csv files row by row, leaving out what is not an outcome: clock readings and
the job key (which names the job's format, not its result). Exit 0 when every row matches.

    .venv/bin/python benchmarks/compare_results.py BEFORE/results.csv AFTER/results.csv
"""

from __future__ import annotations

import csv
import json
import sys
from pathlib import Path

#: Columns that are not outcomes: the key, and clock readings (in the row and inside its extras).
IGNORED = ("key", "wall_s", "llm_seconds")
IGNORED_EXTRAS = ("training_seconds",)
IDENTITY = ("suite", "map", "query", "row", "seed")


def rows(path: Path) -> dict[tuple[str, ...], dict[str, object]]:
    with path.open(newline="") as handle:
        found = {}
        for row in csv.DictReader(handle):
            extras = json.loads(row.get("extras") or "{}")
            kept: dict[str, object] = {k: v for k, v in row.items() if k not in IGNORED and k != "extras"}
            kept["extras"] = {k: v for k, v in extras.items() if k not in IGNORED_EXTRAS}
            found[tuple(row[k] for k in IDENTITY)] = kept
        return found


def main() -> int:
    before, after = rows(Path(sys.argv[1])), rows(Path(sys.argv[2]))
    differences = [f"only in {sys.argv[1]}: {key}" for key in before.keys() - after.keys()]
    differences += [f"only in {sys.argv[2]}: {key}" for key in after.keys() - before.keys()]
    for key in sorted(before.keys() & after.keys()):
        changed = [c for c in before[key] if before[key][c] != after[key].get(c)]
        if changed:
            differences.append(f"{key}: " + "; ".join(f"{c} {before[key][c]} -> {after[key].get(c)}" for c in changed))
    print(f"{len(before)} rows before, {len(after)} after, {len(differences)} differences")
    for line in differences[:50]:
        print("  " + line)
    return 1 if differences else 0


if __name__ == "__main__":
    raise SystemExit(main())
