"""Task files lint as tasks: the schema, the task checks, each step's binding, the chain from step to step.

Parametrised over the files on disk: every shipped task lints clean, and every bad task fixture
(``tests/data/invalid_tasks/error_<reason>.yaml``, first line ``# expect: CODE LINE:COL MESSAGE-FRAGMENT``)
gives exactly its one located finding.
"""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from secrun.exceptions import SpecError
from secrun.paths import ACTIONS, TASKS
from secrun.runs.task import run_task
from secrun.spec import RelationValue, Role, lint_file, load_action
from secrun.spec.library import file_kind, lint_targets
from secrun.spec.task import load_task_file
from secrun.spec.task_lint import Known, leave, pair, start_values
from tests.support.data import DATA
from tests.support.expect import expectation

TASK_FILES = sorted(TASKS.glob("*.yaml"))
INVALID_TASKS = sorted((DATA / "invalid_tasks").glob("*.yaml"))
#: Every code the task lint gives, each with its fixture.
TASK_CODES = {
    "chain-mismatch",
    "unknown-object",
    "unused-role",
    "duplicate-binding",
    "missing-capability",
    "unbound-role",
    "no-goal",
    "unknown-action",
    "bad-action",
    "reserved-name",
    "bad-support",
    "not-applicable",
    "bad-container",
    "not-randomisable",
    "bad-range",
    "bad-length",
    "unknown-key",
    "out-of-reach",
    "unstable-object",
    "cover-too-small",
    "tool-not-held",
    "second-held-tool",
    "too-wide",
    "inside-solid",
}


def test_three_tasks_or_more_one_of_four_different_actions_or_more() -> None:
    assert len(TASK_FILES) >= 3, [p.name for p in TASK_FILES]
    kinds = [len({Path(s.action).stem for s in load_task_file(p).steps}) for p in TASK_FILES]
    assert max(kinds) >= 4, dict(zip([p.stem for p in TASK_FILES], kinds, strict=True))


@pytest.mark.parametrize("path", TASK_FILES, ids=[p.stem for p in TASK_FILES])
def test_every_shipped_task_lints_clean_as_a_task(path: Path) -> None:
    assert file_kind(path, None) == "task"
    assert lint_file(path) == []
    assert path.read_text().startswith("# yaml-language-server: $schema=../../schemas/task.schema.json\n")
    assert load_task_file(path).name == path.stem


def test_a_folder_lint_covers_the_tasks() -> None:
    files, _ = lint_targets([ACTIONS])
    assert set(TASK_FILES) <= {p.resolve() for p in files}


@pytest.mark.parametrize("path", INVALID_TASKS, ids=[p.stem for p in INVALID_TASKS])
def test_a_bad_task_gives_its_located_finding(path: Path) -> None:
    """From lint alone; what only the built world shows (reach, the robot's names, settling), from
    building and settling it: lint is then clean."""
    expected = expectation(path)
    assert expected is not None, f"{path.name}: the first line must be '# expect: CODE LINE:COL FRAGMENT'"
    assert re.fullmatch(r"error_[a-z0-9_]+", path.stem)
    findings = lint_file(path)
    if expected.code in NEEDS_PHYSICS and not findings:
        with pytest.raises(SpecError) as caught:
            run_task(load_task_file(path))
        findings = [caught.value]
    assert [(f.code, f.line, f.col) for f in findings] == [(expected.code, expected.line, expected.col)], (
        "\n".join(map(str, findings))
    )
    assert expected.fragment in findings[0].message
    assert str(findings[0]).startswith(f"{path}:{expected.line}:{expected.col}: {expected.code}: ")


#: Codes that only the built world can show (lint leaves them to the run).
NEEDS_PHYSICS = {"out-of-reach", "unstable-object", "cover-too-small", "reserved-name", "too-wide"}


def test_every_task_code_has_a_fixture() -> None:
    codes = {e.code for p in INVALID_TASKS if (e := expectation(p)) is not None}
    assert codes >= TASK_CODES, sorted(TASK_CODES - codes)


def test_a_bad_task_is_bad_input_exit_2() -> None:
    from secrun.cli import main

    assert main(["task", str(INVALID_TASKS[0])]) == 2


def test_loading_a_bad_task_raises_its_located_error() -> None:
    with pytest.raises(SpecError, match=r"error_bad_range\.yaml:8:14: bad-range: "):
        load_task_file(DATA / "invalid_tasks" / "error_bad_range.yaml")


def test_the_chain_is_tracked_by_object_pair_through_the_bindings() -> None:
    task = load_task_file(TASKS / "cup_round_trip.yaml")
    known = start_values(task)
    assert known[pair("cup", "table")] == Known(RelationValue.T, "the scene")
    assert known[pair("hand", "bucket")].value is RelationValue.N
    put_on = load_action(ACTIONS / "put_on.yaml")
    leave(
        known, {Role.TOOL: "hand", Role.OBJ1: "cup", Role.OBJ2: "bucket", Role.PLACE: "table"}, put_on, "s0"
    )
    assert known[pair("bucket", "cup")] == Known(RelationValue.T, "s0")
    assert known[pair("cup", "table")].value is RelationValue.N
    # dont_care rows say nothing: put_on's tool-obj2 row leaves hand-bucket as the scene had it.
    assert known[pair("hand", "bucket")].by == "the scene"


def test_what_a_last_column_sees_is_no_longer_hidden() -> None:
    task = load_task_file(TASKS / "move_the_hidden_block.yaml")
    known = start_values(task)
    assert known[pair("block", "table")].value is RelationValue.A  # under the cover
    assert pair("block", "hand") not in known  # touch never reads A: unknown
    uncover = load_action(ACTIONS / "uncover.yaml")
    leave(
        known, {Role.TOOL: "hand", Role.OBJ1: "cover", Role.OBJ2: "block", Role.PLACE: "table"}, uncover, "s0"
    )
    assert known[pair("block", "table")] == Known(RelationValue.T, "s0")
    assert all(k.value is not RelationValue.A for names, k in known.items() if "block" in names)


def test_a_held_tool_starts_in_the_hand_touching_nothing_else() -> None:
    task = load_task_file(TASKS / "slice_and_chop.yaml")
    assert task.held() == "knife"
    known = start_values(task)
    assert known[pair("hand", "knife")] == Known(RelationValue.T, "the scene")
    assert all(known[pair("knife", o)].value is RelationValue.N for o in ("table", "cucumber", "carrot"))
    assert known[pair("cucumber", "table")].value is RelationValue.T
    cut = load_action(ACTIONS / "cut.yaml")
    leave(known, {Role.TOOL: "knife", Role.OBJ1: "cucumber", Role.PLACE: "table"}, cut, "s0")
    assert known[pair("cucumber", "knife")] == Known(RelationValue.N, "s0")
    # The knife moved, and the hand is no role of cut: what was known of the two is forgotten.
    assert pair("hand", "knife") not in known
