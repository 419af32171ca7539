"""The terminal as a person uses it: `llmastar plan --interactive` in a real pseudo-terminal (pexpect), with
every new action typed at the prompt: a reward, a binding veto, undo, the set-up, intermediate results,
an edit; then the transcript replays. Every expect has a timeout, so a regression fails, never hangs."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pexpect

ROOT = Path(__file__).resolve().parents[2]
TIMEOUT_S = 60


def spawn(*args: str) -> pexpect.spawn:
    child = pexpect.spawn(sys.executable, ["-m", "llmastar.cli", *args], cwd=str(ROOT), encoding="utf-8",
                          timeout=TIMEOUT_S, dimensions=(60, 200), env={"TERM": "dumb", "PATH": "/usr/bin:/bin"})
    return child


def test_every_action_at_a_real_terminal_and_the_transcript_replays(tmp_path):
    path = tmp_path / "t.json"
    child = spawn("plan", "--map", "double-door-24", "--planner", "llm-astar", "--advisor", "person",
                  "--interactive", "--veto", "binding", "--env-value", "bonus", "--transcript", str(path))
    child.expect("vetoes are binding")
    child.expect(r"proposal 0: sub-goal \(19, 1\)")
    child.sendline("help")
    child.expect("~ avoid, = prefer")
    child.sendline("reward avoid 0,0-3,3")
    child.expect(r"reward noted: avoid \(0, 0\)-\(3, 3\); it enters the environment value's reward layout")
    child.sendline("setup")
    child.expect("No LLM is asked: you answer every question yourself")
    child.sendline("edit 23,23")
    child.expect(r"\(23, 23\) is an obstacle; the proposal is unchanged\.")
    child.sendline("edit 16,20")
    child.expect(r"decision on proposal 0: edit \(16, 20\)")
    child.expect("stage 1 done")
    child.expect(r"proposal 1: sub-goal \(19, 1\) from \(16, 20\)")
    child.sendline("show")
    child.expect(r"so far: stage 1, path 16 cells, \d+ closed and \d+ open cells, 1 sub-goals")
    child.sendline("undo")
    child.expect("undid your edit of proposal 0; it will be shown again.")
    child.expect(r"proposal 0: sub-goal \(19, 1\) from \(1, 22\)")
    child.sendline("edit 18,3")
    child.expect(r"proposal 1: sub-goal \(19, 1\) from \(18, 3\)")
    child.sendline("accept")
    child.expect("finished: found")
    child.expect(pexpect.EOF)
    child.close()
    assert child.exitstatus == 0
    transcript = json.loads(path.read_text())
    assert [d["action"] for d in transcript["decisions"]] == ["edit", "accept"]
    assert transcript["decisions"][0]["cell"] == [18, 3]
    assert transcript["guidance"][0]["rewards"] == [{"top": 0, "left": 0, "bottom": 3, "right": 3, "kind": "avoid"}]
    assert transcript["result"]["veto"] == "binding"
    replayed = subprocess.run([sys.executable, "-m", "llmastar.cli", "replay", str(path)], capture_output=True,
                              text=True, cwd=ROOT, timeout=TIMEOUT_S)
    assert replayed.returncode == 0 and "the same result (found" in replayed.stdout


def test_a_binding_veto_at_the_terminal_ends_with_no_path_and_says_what_was_vetoed(tmp_path):
    maze = tmp_path / "detour.txt"
    maze.write_text(".....\n####.\n.....\n")
    child = spawn("plan", "--map", str(maze), "--start", "0,0", "--goal", "2,0", "--planner", "llm-astar-step",
                  "--advisor", "person", "--interactive", "--veto", "binding", "--transcript", str(tmp_path / "t.json"))
    child.expect(r"proposal 0: from \(0, 0\) take \(0, 1\) g 1.0 \+ h 2.4142 = f 3.4142")  # octile h to (2, 0)
    child.sendline("decline the top row is flooded")
    child.expect(r"finished: no_path.*no path under the person's binding vetoes \(vetoed: the moves \(0, 0\)->\(0, 1\)\)")
    child.expect(pexpect.EOF)
    child.close()
    assert child.exitstatus != 0
