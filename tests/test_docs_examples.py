"""The examples of README.md and the docs site are run as a reader would copy them: each fenced Python block runs
in a fresh interpreter, and the output each `print(...)  # comment` states is what it prints (`...` stands for
any text); every command of getting started's "First plans" block runs and exits 0, and so do the robot, ROS 2
and memory commands of the guides. So documentation that drifts from the code fails here, not in a user's
hands."""

from __future__ import annotations

import fnmatch
import re
import shlex
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
BLOCK = re.compile(r"```python\n(.*?)```", re.S)
#: A print whose line ends with the output it states.
STATED = re.compile(r"^\s*print\(.*\)\s+#\s*(.+?)\s*$")

#: The examples load the embedded model and train PPO.
pytestmark = pytest.mark.slow


#: The pages whose Python blocks run.
PAGES = ("README.md", "docs/getting-started.md", "docs/guides/robots.md")


def blocks() -> list[str]:
    return [block for page in PAGES for block in BLOCK.findall((ROOT / page).read_text(encoding="utf-8"))]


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


#: README's placeholder for the reader's own map: the test gives it a real one where the example's cells are free.
OWN_MAP = ROOT / "tests" / "data" / "shared" / "benchmarks" / "movingai" / "random512-10-0.map"


def section_commands(heading: str, page: str = "docs/getting-started.md") -> list[str]:
    """The commands of the first bash block under the page's `heading`, comments removed."""
    section = (ROOT / page).read_text(encoding="utf-8").split(f"## {heading}", 1)[1]
    block = section.split("```bash\n", 1)[1].split("```", 1)[0]
    return [line.split("  #", 1)[0].strip() for line in block.splitlines() if line.strip()]


def using_it_commands() -> list[str]:
    return section_commands("First plans")


def run_in(folder: Path, command: str) -> subprocess.CompletedProcess:
    args = shlex.split(command.removeprefix(".venv/bin/llmastar "))
    return subprocess.run([sys.executable, "-m", "llmastar.cli", *args], cwd=folder, capture_output=True, text=True,
                          timeout=900)


#: The flags whose value is a file the command writes.
WRITES = ("--figure", "--out", "--llm-cache")


def files_named(command: str) -> set[str]:
    """The files a command names: the values with a dot or a slash (a map file, a figure, a record, a model)."""
    return {word for word in shlex.split(command)[1:] if not word.startswith("-") and ("." in word or "/" in word)}


def command_chains(commands: list[str]) -> list[list[str]]:
    """The commands in chains that run in order, each independent of the others: a command that names a file an
    earlier command named (it reads what that one wrote) joins that one's chain."""
    chains: list[list[str]] = []
    for command in commands:
        joined = next((chain for chain in chains if any(files_named(command) & files_named(c) for c in chain)), None)
        if joined is None:
            chains.append([command])
        else:
            joined.append(command)
    return chains


def test_the_using_it_block_has_its_commands_and_its_chains():
    commands = using_it_commands()
    assert len(commands) >= 10 and all(c.startswith(".venv/bin/llmastar ") for c in commands)
    chains = command_chains(commands)
    assert sorted(c for chain in chains for c in chain) == sorted(commands)  # each command runs, once
    assert any("--llm-replay" in chain[-1] and len(chain) == 2 for chain in chains)  # replay reads the record
    assert any("--model ppo/" in chain[-1] and "train-ppo" in chain[0] for chain in chains)  # plans with the model


@pytest.mark.parametrize("chain", command_chains(using_it_commands()),
                         ids=lambda chain: " then ".join(c.removeprefix(".venv/bin/llmastar ")[:40] for c in chain))
def test_every_using_it_command_runs_and_exits_zero(chain, tmp_path):
    """In a fresh folder, in order (a later command reads what an earlier one wrote), each exits 0 and writes the
    files it is told to."""
    shutil.copy(OWN_MAP, tmp_path / "my.map")
    for command in chain:
        done = run_in(tmp_path, command)
        assert done.returncode == 0, f"{command}: {done.stderr[-500:]}"
        words = shlex.split(command)
        for flag in WRITES:
            if flag in words:
                written = words[words.index(flag) + 1]
                assert (tmp_path / written).exists(), f"{command} did not write {written}"


def test_every_robot_command_runs_on_the_ros_example_and_says_what_the_robot_is(tmp_path):
    shutil.copytree(ROOT / "docs" / "examples", tmp_path / "docs" / "examples")
    commands = section_commands("A robot with a size", "docs/guides/robots.md")
    assert len(commands) >= 4 and all(c.startswith(".venv/bin/llmastar ") for c in commands)
    for command in commands:
        done = run_in(tmp_path, command)
        assert done.returncode == 0, f"{command}: {done.stderr[-500:]}"
        assert "robot: " in done.stdout, done.stdout
    assert (tmp_path / "robot.png").exists() and (tmp_path / "walk.gif").exists() and (tmp_path / "walk.png").exists()


def test_the_memory_commands_walk_as_the_readme_says(tmp_path):
    """The two walks of "What the robot remembers": the second, with the first's memory, as the guide states it."""
    first, second = section_commands("What the robot remembers", "docs/guides/unknown-terrain.md")
    told = (ROOT / "docs/guides/unknown-terrain.md").read_text(encoding="utf-8").split("## What the robot remembers", 1)[1]
    walked = [run_in(tmp_path, command) for command in (first, second)]
    assert all(done.returncode == 0 for done in walked), walked[-1].stderr
    assert "path length 35 cells" in walked[0].stdout and "13 replans" in walked[0].stdout
    assert "1052 cells in all" in walked[0].stdout and "memory: started dd24.json (1 walk now)" in walked[0].stdout
    assert "path length 32 cells" in walked[1].stdout and "0 replans" in walked[1].stdout
    assert "191 cells in all" in walked[1].stdout and "prior memory" in walked[1].stdout
    assert "walks 35 cells" in told and "13 replans and 1,052 cells" in told and "0 replans and 191 cells" in told


def test_every_ros2_command_plans_from_pose_to_pose_and_writes_its_path(tmp_path):
    shutil.copytree(ROOT / "docs" / "examples", tmp_path / "docs" / "examples")
    commands = section_commands("On a ROS 2 robot", "docs/guides/robots.md")
    assert len(commands) >= 3 and all("--path-out" in c for c in commands)
    for command in commands:
        done = run_in(tmp_path, command)
        assert done.returncode == 0, f"{command}: {done.stderr[-500:]}"
        assert "path written to" in done.stdout, done.stdout
    assert (tmp_path / "plan" / "metadata.yaml").exists() and (tmp_path / "plan.csv").exists()
    assert (tmp_path / "plan.json").exists()
