"""A bug of secrun while checking one file is that file's located ``internal-error`` finding, not a traceback.

No file on disk should make secrun fail, so the bug is provoked: a check that raises for one file only. A
lint of a folder still reports every other file's findings (before, one crashing file discarded them all);
``secrun lint --format json`` lists the finding too; ``secrun ACTION.yaml`` prints it as one located line
and exits 2.
"""

from __future__ import annotations

import json
import shutil
from pathlib import Path
from typing import Any

import pytest

from secrun.cli import main
from secrun.exceptions import SpecError
from secrun.paths import ACTIONS, SCENES
from secrun.spec import Action, check_action_file, lint_file, load_action, load_scene_for
from secrun.spec import lint as spec_lint
from secrun.spec import loading as spec_loading
from secrun.spec import scene_lint as spec_scene_lint
from tests.support.data import INVALID

#: The file the provoked bug strikes.
CRASHING = "crashing.yaml"


def _crash_on(name: str, check: Any) -> Any:
    """``check``, but raising a KeyError (as a bug would) for the file called ``name``."""

    def crashing(action: Any, doc: Any, *rest: Any) -> Any:
        if Path(doc.path).name == name:
            raise KeyError("obj3")
        return check(action, doc, *rest)

    return crashing


@pytest.fixture
def folder(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Path:
    """A folder of a clean action, an action with one finding, and the file the bug strikes."""
    shutil.copy(ACTIONS / "put_on.yaml", tmp_path / "put_on.yaml")
    shutil.copy(INVALID / "error_bad_type.yaml", tmp_path / "error_bad_type.yaml")
    shutil.copy(ACTIONS / "push.yaml", tmp_path / CRASHING)
    monkeypatch.setattr(spec_lint, "lint_action", _crash_on(CRASHING, spec_lint.lint_action))
    return tmp_path


def test_a_bug_is_the_files_located_finding(folder: Path) -> None:
    (finding,) = lint_file(folder / CRASHING)
    assert (finding.code, finding.line, finding.col) == ("internal-error", 1, 1)
    assert str(finding) == (
        f"{folder / CRASHING}:1:1: internal-error: secrun failed while checking this file: KeyError: 'obj3'; "
        "this is a bug in secrun, please report it with the file"
    )


def test_a_folder_lint_keeps_the_other_files_findings(folder: Path, capsys: pytest.CaptureFixture) -> None:
    assert main(["lint", str(folder)]) == 1
    out = capsys.readouterr()
    lines = out.out.splitlines()
    assert sorted(line.split(": ")[1] for line in lines) == ["bad-type", "internal-error"], out.out
    assert f"{folder / CRASHING}:1:1: internal-error: secrun failed while checking this file" in out.out
    assert "3 file(s) checked, 2 finding(s) in 2 file(s)" in out.err
    assert "Traceback" not in out.out + out.err


def test_the_json_lint_lists_it(folder: Path, capsys: pytest.CaptureFixture) -> None:
    assert main(["lint", "--format", "json", str(folder)]) == 1
    report = json.loads(capsys.readouterr().out)
    assert report["files"] == 3
    codes = {Path(f["path"]).name: f["code"] for f in report["findings"]}
    assert codes == {"error_bad_type.yaml": "bad-type", CRASHING: "internal-error"}


def test_showing_the_action_prints_one_located_line_exit_2(
    folder: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture
) -> None:
    monkeypatch.setattr(spec_loading, "lint_action", _crash_on(CRASHING, spec_loading.lint_action))
    assert main([str(folder / CRASHING)]) == 2
    err = capsys.readouterr().err
    assert err.splitlines() == [
        f"secrun: {folder / CRASHING}:1:1: internal-error: secrun failed while checking this file: "
        "KeyError: 'obj3'; this is a bug in secrun, please report it with the file"
    ]
    with pytest.raises(SpecError, match="internal-error"):
        check_action_file(folder / CRASHING)
    assert isinstance(load_action(folder / "put_on.yaml"), Action)


def test_a_scene_for_a_run_too(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    shutil.copy(SCENES / "put_on.yaml", tmp_path / CRASHING)

    def crashing(scene: Any) -> Any:
        raise KeyError("obj3")

    monkeypatch.setattr(spec_scene_lint, "check_scene", crashing)
    action = load_action(ACTIONS / "put_on.yaml")
    with pytest.raises(SpecError, match=r"1:1: internal-error: .*KeyError: 'obj3'") as caught:
        load_scene_for(tmp_path / CRASHING, action)
    assert caught.value.path == str(tmp_path / CRASHING)


def test_a_secrun_error_is_left_as_it_is(tmp_path: Path) -> None:
    """Only what secrun did not mean is an internal error: a located finding keeps its code."""
    (tmp_path / "x.yaml").write_text("name: [unclosed\n")
    with pytest.raises(SpecError, match="yaml-syntax"):
        check_action_file(tmp_path / "x.yaml")
