"""The expectation a fixture of bad input states in its first line, and the codes the authoring guide lists.

A fixture (tests/data/invalid/, invalid_scenes/, invalid_tasks/, warnings/) opens with
``# expect: CODE LINE:COL MESSAGE-FRAGMENT``.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from pathlib import Path

from secrun.paths import ACTIONS

_EXPECT = re.compile(rb"^# expect: (?P<code>[a-z-]+) (?P<line>\d+):(?P<col>\d+) (?P<fragment>.+?)\r?$")


@dataclass(frozen=True)
class Expectation:
    code: str
    line: int
    col: int
    fragment: str


def expectation(path: Path) -> Expectation | None:
    """The expectation in the fixture's first line, or None when it has none."""
    first = path.read_bytes().split(b"\n", 1)[0]
    match = _EXPECT.match(first)
    if match is None:
        return None
    return Expectation(
        match["code"].decode(), int(match["line"]), int(match["col"]), match["fragment"].decode()
    )


def documented_codes(*, warnings: bool) -> set[str]:
    """The codes listed in section 10 of the authoring guide (table rows that start with a code): the
    errors' tables, or the warnings' (the tables after the **Warnings** heading)."""
    guide = (ACTIONS / "README.md").read_text()
    section = guide.split("## 10.", 1)[1].split("\n## ", 1)[0]
    errors, _, rest = section.partition("**Warnings**")
    return set(re.findall(r"^\| `([a-z-]+)` \|", rest if warnings else errors, flags=re.MULTILINE))
