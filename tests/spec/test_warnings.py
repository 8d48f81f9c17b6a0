"""Lint warnings: chains the primitives are not sure to produce, reported without failing the file.

Every fixture in tests/data/warnings/ (``warn_<reason>.yaml``, first line ``# expect: CODE LINE:COL
FRAGMENT``) gives exactly that warning and no error: it loads, `secrun lint` prints it and exits 0 (1 with
``--strict``), and the dry run prints it and shows the machine. Beside them, the cases each rule must let
pass (what the library's actions do).
"""

from __future__ import annotations

import json
import re
import subprocess
from pathlib import Path

import pytest

from secrun.cli import main
from secrun.paths import ACTIONS
from secrun.sec.lint import lint_files
from secrun.spec import Action, lint_document, load_action, load_text
from tests.support.cli import secrun_script
from tests.support.data import WARNINGS
from tests.support.expect import documented_codes, expectation

FIXTURES = sorted(WARNINGS.glob("*.yaml"))


def _lint(*args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [secrun_script(), "lint", *args], capture_output=True, text=True, timeout=120, check=False
    )


@pytest.mark.parametrize("path", FIXTURES, ids=[p.stem for p in FIXTURES])
def test_fixture_gives_its_one_located_warning(path: Path) -> None:
    assert re.fullmatch(r"warn_[a-z0-9_]+", path.stem), f"{path.name}: name it warn_<reason>.yaml"
    expected = expectation(path)
    assert expected is not None, f"{path.name}: the first line must be '# expect: CODE LINE:COL FRAGMENT'"
    assert path.read_text().splitlines()[1].startswith("# fault: ")
    findings = lint_files([path])
    assert [(f.code, f.severity) for f in findings] == [(expected.code, "warning")], "\n".join(
        map(str, findings)
    )
    (finding,) = findings
    assert (finding.line, finding.col) == (expected.line, expected.col), str(finding)
    assert expected.fragment in finding.message
    # The text line keeps the file:line:col: code: form; the message says it is a warning.
    assert str(finding) == f"{path}:{finding.line}:{finding.col}: {finding.code}: warning: {finding.message}"
    assert isinstance(load_action(path), Action), "a warning does not stop the file from loading"


def test_every_warning_code_is_documented_and_has_a_fixture() -> None:
    documented = documented_codes(warnings=True)
    covered = {e.code for p in FIXTURES if (e := expectation(p))}
    assert documented == covered == {"no-grasp-for-touch", "no-retreat", "type-similar"}


def test_lint_prints_warnings_and_passes_unless_strict() -> None:
    result = _lint(str(WARNINGS))
    assert result.returncode == 0, result.stdout + result.stderr
    assert len(result.stdout.splitlines()) == len(FIXTURES)
    assert all(": warning: " in line for line in result.stdout.splitlines())
    assert f"0 finding(s) in 0 file(s), {len(FIXTURES)} warning(s)" in result.stderr
    assert _lint("--strict", str(WARNINGS)).returncode == 1
    report = json.loads(_lint("--format", "json", str(WARNINGS)).stdout)
    assert {f["severity"] for f in report["findings"]} == {"warning"}
    assert all(not f["message"].startswith("warning") for f in report["findings"])


@pytest.mark.parametrize("path", FIXTURES, ids=[p.stem for p in FIXTURES])
def test_the_dry_run_prints_the_warning_and_the_machine(
    path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    assert main([str(path)]) == 0
    captured = capsys.readouterr()
    expected = expectation(path)
    assert expected is not None
    (line,) = captured.err.splitlines()
    assert line.startswith(f"secrun: {path}:{expected.line}:{expected.col}: {expected.code}: warning: ")
    assert "S1" in captured.out and "constant (must hold throughout)" in captured.out


def _variant(fixture: str, old: str, new: str, tmp_path: Path) -> list[str]:
    """The codes of the fixture's findings with ``old`` replaced by ``new`` (named as its file)."""
    text = (WARNINGS / f"{fixture}.yaml").read_text()
    assert old in text
    return [f.code for f in lint_document(load_text(text.replace(old, new), tmp_path / f"{fixture}.yaml"))]


@pytest.mark.parametrize(
    ("old", "new"),
    [
        # A grasp closes the pads on the object: the tactile row can become T.
        ("{exert: {force: 4.0, direction: down, duration: 0.2}}]", "{move: {at: obj1}}, grasp]"),
        # Sensed as the library's poke senses it, by the wrist's force.
        ("tool-obj1:  [variable,  tactile]", "tool-obj1:  [variable,  force]"),
        # A watched row that stays T is no change to produce.
        ("tool-obj1:  [variable,  tactile]", "tool-obj1:  [dont_care, tactile]"),
    ],
    ids=["grasped", "force", "dont_care"],
)
def test_no_grasp_for_touch_passes_what_a_grasp_or_another_sensor_gives(
    old: str, new: str, tmp_path: Path
) -> None:
    codes = _variant("warn_no_grasp_for_touch", old, new, tmp_path)
    assert "no-grasp-for-touch" not in codes, codes


def test_a_held_tool_touches_with_its_own_geoms_and_needs_no_grasp(tmp_path: Path) -> None:
    text = (WARNINGS / "warn_no_grasp_for_touch.yaml").read_text()
    text = text.replace("roles: {tool: hand, obj1: pushable", "roles: {tool: held_tool, obj1: cuttable")
    text = text.replace("S1: [close, ", "S1: [")
    findings = lint_document(load_text(text, tmp_path / "warn_no_grasp_for_touch.yaml"))
    assert findings == [], "\n".join(map(str, findings))


@pytest.mark.parametrize(
    "retreat",
    [
        "{move: {over: obj1, height: 0.06}}",  # up off the box, as push does
        "{move: {to: {behind: obj1, toward: goal, gap: 0.05, arrived: true}, speed: 0.05}}",  # back off it
        "{move: {behind: obj1, toward: goal, gap: 0.0, height: 0.08, arrived: true}}",  # up along its side
    ],
    ids=["over", "gap", "up"],
)
def test_no_retreat_passes_a_move_away_first(retreat: str, tmp_path: Path) -> None:
    codes = _variant("warn_no_retreat", "{move: home}]", f"{retreat}, {{move: home}}]", tmp_path)
    assert codes == [], codes


@pytest.mark.parametrize(
    "away",
    [
        "{move: {onto: goal, height: 0.1}}",  # a point of the scene, not of the box
        "{move: {to: pushed, speed: 0.05}}",  # relative to the box, but still touching it
    ],
    ids=["goal", "still-touching"],
)
def test_no_retreat_warns_of_moves_that_do_not_leave_the_object(away: str, tmp_path: Path) -> None:
    codes = _variant("warn_no_retreat", "{move: home}]", f"{away}, {{move: home}}]", tmp_path)
    assert codes == ["no-retreat"], codes


def test_no_retreat_passes_a_release_and_a_held_object(tmp_path: Path) -> None:
    """put_on's hand lets go of the cup and goes home: a held object is not dragged by the grip it left."""
    text = (ACTIONS / "put_on.yaml").read_text()
    assert "S4: [ungrasp, {move: lifted}, {move: home}]" in text
    text = text.replace("S4: [ungrasp, {move: lifted}, {move: home}]", "S4: [ungrasp, {move: home}]")
    findings = lint_document(load_text(text, tmp_path / "put_on.yaml"))
    assert findings == [], "\n".join(map(str, findings))


def test_the_library_has_no_warnings() -> None:
    warned = [f for f in lint_files(sorted(ACTIONS.glob("*.yaml"))) if f.is_warning]
    assert warned == [], "\n".join(map(str, warned))
