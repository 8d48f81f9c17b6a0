"""What the guides say secrun does, it does: each documented failure example is run and compared.

actions/README.md §9 gives, for every failure kind, a fault to inject into put_on (or the action the
example names) and the sentence the run then prints; each is run here in MuJoCo and must give that kind
and (up to a trailing "...") that sentence.
"""

from __future__ import annotations

import re
import shutil
from pathlib import Path

import pytest

from secrun.fsm import FailureKind
from secrun.paths import ACTIONS
from secrun.runs.action import run_files

GUIDE = ACTIONS / "README.md"


def _failure_examples() -> list[tuple[str, str, str, str, str]]:
    """(kind, action, fault, setting, sentence) of each row of the guide's "Which failure, when" table."""
    text = GUIDE.read_text()
    table = text[text.index("**Which failure, when**") :].split("\n\n")[1]
    rows = []
    for line in table.splitlines()[2:]:
        cells = [c.strip() for c in line.strip("|").split("|")]
        kind, _, example, sentence = cells
        spans = re.findall(r"`([^`]*)`", example)
        named = re.search(r"` in (\w+)", example)
        action = named.group(1) if named else "put_on"
        rows.append((kind.strip("`"), action, spans[0], spans[1] if len(spans) > 1 else "", sentence))
    return rows


def test_the_guide_gives_an_example_of_every_failure_kind() -> None:
    assert sorted(kind for kind, *_ in _failure_examples()) == sorted(k.value for k in FailureKind)


def test_an_example_in_another_action_is_read_as_such() -> None:
    assert ("misplaced", "pick_place") in {(kind, name) for kind, name, *_ in _failure_examples()}


@pytest.mark.parametrize(
    ("kind", "name", "fault", "setting", "sentence"), _failure_examples(), ids=lambda v: str(v)[:30]
)
def test_each_documented_failure_is_what_the_run_says(
    kind: str, name: str, fault: str, setting: str, sentence: str, tmp_path: Path
) -> None:
    action = ACTIONS / f"{name}.yaml"
    if setting:  # the example needs the action with this setting (a shorter timeout)
        shutil.copytree(ACTIONS / "scenes", tmp_path / "scenes")
        text = action.read_text()
        action = tmp_path / f"{name}.yaml"
        action.write_text(text.replace("\nstates:", f"\n{setting}\nstates:", 1))
    failure = run_files(action, faults=[fault]).outcome.failure
    assert failure is not None and failure.kind.value == kind, failure
    assert failure.sentence.startswith(sentence.removesuffix(" ...")), failure.sentence
