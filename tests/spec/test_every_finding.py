"""The dry run and the run show every error of the file at fault, one located line each, not the first.

`secrun ACTION.yaml` and `secrun ACTION.yaml --scene` print each error of the action file (schema or
semantic) as `secrun: file:line:col: code: message`, at most 20 and then how many more, and exit 2; a scene
file's problems that need no physics are all printed the same way before anything is built.
"""

from __future__ import annotations

import re
import shutil
from pathlib import Path

import pytest

from secrun.cli import main
from secrun.exceptions import SHOWN, SpecError, SpecErrors
from secrun.paths import ACTIONS, SCENES
from secrun.spec import load_action

LINE = re.compile(r"^secrun: (?P<path>.+?):(?P<line>\d+):(?P<col>\d+): (?P<code>[a-z-]+): (?P<message>.+)$")
PUT_ON = (ACTIONS / "put_on.yaml").read_text()


def _put_on(tmp_path: Path, *edits: tuple[str, str]) -> Path:
    """put_on with each ``(old, new)`` edit applied once, and its default scene beside it."""
    text = PUT_ON
    for old, new in edits:
        assert old in text, old
        text = text.replace(old, new, 1)
    path = tmp_path / "put_on.yaml"
    path.write_text(text)
    (tmp_path / "scenes").mkdir(exist_ok=True)
    shutil.copy(SCENES / "put_on.yaml", tmp_path / "scenes")
    return path


SCHEMA_FAULTS = (
    ("obj1: graspable", "obj1: grabbable"),
    ("obj2-place: T T T T T", "obj2-place: T T X T T"),
    ("grasp_obj1: {at: obj1}", "grasp_obj1: {at: obj1, hieght: 0.01}"),
)
SEMANTIC_FAULTS = (
    ("name: put_on", "name: put_onto"),
    ("{move: lifted}", "{move: lifted_high}"),
    ("obj2-place: [constant,  vision]", "obj2-place: [constant,  tactile]"),
)


@pytest.mark.parametrize("scene", [False, True], ids=["dry-run", "run"])
@pytest.mark.parametrize(
    ("faults", "codes"),
    [
        (SCHEMA_FAULTS, ["bad-value", "bad-row", "unknown-key"]),
        (SEMANTIC_FAULTS, ["name-mismatch", "sensor-mismatch", "unknown-position"]),
    ],
    ids=["schema", "semantic"],
)
def test_every_error_of_the_action_is_one_located_line(
    faults: tuple[tuple[str, str], ...],
    codes: list[str],
    scene: bool,
    tmp_path: Path,
    capsys: pytest.CaptureFixture[str],
) -> None:
    path = _put_on(tmp_path, *faults)
    assert main([str(path), *(["--scene"] if scene else [])]) == 2
    captured = capsys.readouterr()
    assert captured.out == ""
    lines = [LINE.match(line) for line in captured.err.splitlines()]
    assert all(lines), captured.err
    assert sorted(m["code"] for m in lines if m) == sorted(codes)
    assert {m["path"] for m in lines if m} == {str(path)}
    positions = [(int(m["line"]), int(m["col"])) for m in lines if m]
    assert positions == sorted(positions), "in file order"


def test_many_errors_are_capped_with_a_count(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    path = tmp_path / "put_on.yaml"
    many = "".join(f"  p{i}: {{over: obj9}}\n" for i in range(SHOWN + 5))
    path.write_text(PUT_ON.replace("positions:\n", "positions:\n" + many))
    assert main([str(path)]) == 2
    lines = capsys.readouterr().err.splitlines()
    assert len(lines) == SHOWN + 1, lines
    assert all(LINE.match(line) for line in lines[:-1])
    assert lines[-1].startswith("secrun: ... and 5 more (`secrun lint ")


def test_load_action_raises_them_all_and_reads_as_the_first(tmp_path: Path) -> None:
    path = _put_on(tmp_path, *SEMANTIC_FAULTS)
    with pytest.raises(SpecError) as caught:
        load_action(path)
    err = caught.value
    assert isinstance(err, SpecErrors)
    assert [e.code for e in err.errors] == ["name-mismatch", "sensor-mismatch", "unknown-position"]
    assert (err.code, err.line, err.col) == (err.errors[0].code, err.errors[0].line, err.errors[0].col)
    assert str(err).splitlines() == [str(e) for e in err.errors]


def test_a_scene_given_as_the_action_says_so(capsys: pytest.CaptureFixture[str]) -> None:
    scene = SCENES / "put_on.yaml"
    assert main([str(scene)]) == 2
    (line,) = capsys.readouterr().err.splitlines()
    assert line.startswith(f"secrun: {scene}:3:1: not-an-action: {scene} is a scene file")
    assert f"secrun ACTION.yaml --scene {scene}" in line


def test_every_problem_of_the_scene_file_is_printed_before_the_run(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    scene = tmp_path / "scene.yaml"
    text = (SCENES / "pick_place.yaml").read_text()
    text = re.sub(r"^goal: .*\n", "", text, flags=re.MULTILINE)
    text = re.sub(r"^  goal: .*\n", "", text, flags=re.MULTILINE)  # its randomize entry
    assert "capabilities: [graspable]" in text
    scene.write_text(text.replace("capabilities: [graspable]", "capabilities: [support]"))
    assert main([str(ACTIONS / "pick_place.yaml"), "--scene", str(scene)]) == 2
    lines = [LINE.match(line) for line in capsys.readouterr().err.splitlines()]
    assert all(lines)
    assert sorted(m["code"] for m in lines if m) == ["missing-capability", "no-goal"]
