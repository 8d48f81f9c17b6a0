"""docs/parse.md does what it says: its commands run a shipped task and parse its trace, and every
fragment row it shows (label and ground truth) is in what the parse prints; the README lists the command."""

from __future__ import annotations

import re
import shlex
import subprocess
import sys
from pathlib import Path

from secrun.paths import ROOT

GUIDE = ROOT / "docs" / "parse.md"
BIN = Path(sys.executable).parent


def _blocks() -> list[str]:
    return re.findall(
        r"^```text\n(.*?)^```", GUIDE.read_text(encoding="utf-8"), flags=re.MULTILINE | re.DOTALL
    )


def _rows(text: str) -> list[tuple[str, str]]:
    """(label, ground truth) of every fragment row of a printed parse."""
    found = []
    for line in text.splitlines():
        m = re.match(
            r"\s*\d+\s+\d+–\d+\s+\S+\s+.*?\s{2,}(\S+)\s+\d+\.\d\s+(\d+: .*?✓|\d+: .*?✗.*?)\s*$", line
        )
        if m:
            found.append((m.group(1), " ".join(m.group(2).split())))
    return found


def test_the_documented_parse_is_what_secrun_prints(tmp_path: Path) -> None:
    commands, shown = _blocks()[0], _blocks()[1]
    outputs = []
    for line in commands.strip().splitlines():
        argv = shlex.split(line)
        assert argv[0] == "secrun", line
        run = subprocess.run(
            [str(BIN / "secrun"), *argv[1:]], cwd=tmp_path, capture_output=True, text=True, check=False
        )
        assert run.returncode == 0, run.stderr
        outputs.append(run.stdout)
    expected = _rows(shown)
    assert len(expected) == 6, shown
    assert _rows(outputs[-1]) == expected, outputs[-1]
    assert "manipulator 1 (hand)" in outputs[-1]
    assert re.search(r"recognition 6 of 6 steps \(100 %\)", outputs[-1])


def test_the_readme_lists_secrun_parse() -> None:
    text = (ROOT / "README.md").read_text(encoding="utf-8")
    assert re.search(r"^secrun parse TRACE", text, flags=re.MULTILINE)
    assert "docs/parse.md" in text
