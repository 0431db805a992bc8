"""Every code block of README.md, CONTRIBUTING.md and docs/*.md runs as written.

Python blocks of one file run in order in one interpreter (as a reader pastes them), shell
blocks each in bash, all in a fresh folder with the installed ``gtsom-nav`` on the PATH.
``text`` blocks are diagrams and output, not code. A block meant as an excerpt, or a command
that needs a long job, is marked by an HTML comment on the line before it,
``<!-- skip: NAME -->``, and NAME must be one of :data:`SKIPPED` below with its reason: a
new skip is a decision made here, not in the doc.
"""

from __future__ import annotations

import dataclasses
import json
import os
import re
import subprocess
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
DOCS = [REPO / "README.md", REPO / "CONTRIBUTING.md", *sorted((REPO / "docs").glob("*.md"))]

#: The blocks not run, by the name their mark gives, and why.
SKIPPED = {
    "two-commands": "make run and make test install and build (minutes); CI runs make test",
    "sweep-on-a-cluster": "20 seeds per variant, and a Ray cluster at HOST:6379",
    "report-commands": "a study's sweeps: 20 seeds of 150-500 episodes each (studies/)",
    "excerpt": "an excerpt of the agent's loop in pseudocode, not a program",
    "tuning-sweeps": "the tuning sweeps: 20 seeds x 4 values each",
    "baselines-protocol": "the protocol over seeds S = 0..19, 120k DQN steps each",
    "drive-a-robot": "a live robot (or a simulator) on ROS 2; tests/python/test_ros2_*.py run it",
    "building-benchmark": "make build and a 30-episode benchmark on the real building (minutes)",
}
RUN = {"python": "python", "py": "python", "bash": "shell", "sh": "shell", "shell": "shell"}
NOT_CODE = {"text"}
MARK = re.compile(r"^<!--\s*skip:\s*([a-z0-9-]+)\s*-->$")


@dataclasses.dataclass
class Block:
    path: Path
    line: int  # of the opening fence, 1-based
    lang: str
    text: str
    skip: str | None

    @property
    def where(self) -> str:
        return f"{self.path.relative_to(REPO)}:{self.line}"


def blocks(path: Path) -> list[Block]:
    found: list[Block] = []
    lines = path.read_text(encoding="utf-8").splitlines()
    i = 0
    while i < len(lines):
        m = re.match(r"^```(\S*)\s*$", lines[i])
        if not m:
            i += 1
            continue
        start, lang = i, m.group(1).lower()
        j = i + 1
        while j < len(lines) and not lines[j].startswith("```"):
            j += 1
        prev = next((lines[k].strip() for k in range(start - 1, -1, -1) if lines[k].strip()), "")
        mark = MARK.match(prev)
        found.append(
            Block(
                path,
                start + 1,
                lang,
                "\n".join(lines[start + 1 : j]) + "\n",
                mark and mark.group(1),
            )
        )
        i = j + 1
    return found


ALL = [b for p in DOCS for b in blocks(p)]


def test_the_block_reader_finds_fences_marks_and_languages(tmp_path):
    doc = tmp_path / "x.md"
    doc.write_text("a\n\n<!-- skip: excerpt -->\n```python\nx = 1\n```\n\n```bash\necho hi\n```\n")
    found = blocks(doc)
    assert [(b.lang, b.text, b.skip, b.line) for b in found] == [
        ("python", "x = 1\n", "excerpt", 4),
        ("bash", "echo hi\n", None, 8),
    ]


def test_every_block_has_a_language_and_every_skip_a_reason():
    unlabelled = [b.where for b in ALL if b.lang not in RUN and b.lang not in NOT_CODE]
    assert not unlabelled, f"label these blocks (python, bash, text): {unlabelled}"
    unknown = [f"{b.where}: {b.skip}" for b in ALL if b.skip and b.skip not in SKIPPED]
    assert not unknown, f"skip names not in SKIPPED: {unknown}"
    assert len([b for b in ALL if b.skip]) <= 16  # skips stay the exception


def env_with_venv() -> dict[str, str]:
    env = dict(os.environ)
    env["PATH"] = f"{Path(sys.executable).parent}{os.pathsep}{env.get('PATH', '')}"
    env["MPLBACKEND"] = "Agg"
    return env


#: Runs a file's Python blocks in order in one namespace; names the block that failed.
DRIVER = """
import json, sys, traceback
blocks = json.load(open(sys.argv[1]))
ns = {"__name__": "__main__"}
for where, code in blocks:
    try:
        exec(compile(code, where, "exec"), ns)
    except BaseException:
        traceback.print_exc()
        print(f"FAILED: the block at {where}", file=sys.stderr)
        sys.exit(1)
"""

FILES_WITH_CODE = sorted({b.path for b in ALL if not b.skip and RUN.get(b.lang)})


@pytest.mark.slow
@pytest.mark.parametrize("path", FILES_WITH_CODE, ids=lambda p: str(p.relative_to(REPO)))
def test_the_code_blocks_of_a_doc_run(path, tmp_path):
    mine = [b for b in ALL if b.path == path and not b.skip and b.lang in RUN]
    python = [(b.where, b.text) for b in mine if RUN[b.lang] == "python"]
    if python:
        (tmp_path / "blocks.json").write_text(json.dumps(python))
        (tmp_path / "driver.py").write_text(DRIVER)
        done = subprocess.run(
            [sys.executable, "driver.py", "blocks.json"],
            cwd=tmp_path,
            env=env_with_venv(),
            capture_output=True,
            text=True,
        )
        assert done.returncode == 0, done.stdout + done.stderr
    for b in mine:
        if RUN[b.lang] != "shell":
            continue
        done = subprocess.run(
            ["bash", "-euo", "pipefail", "-c", b.text],
            cwd=tmp_path,
            env=env_with_venv(),
            capture_output=True,
            text=True,
        )
        assert done.returncode == 0, f"{b.where}:\n{done.stdout}{done.stderr}"
