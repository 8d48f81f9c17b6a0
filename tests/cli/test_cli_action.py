"""`secrun ACTION.yaml`: validate, compile and print the machine; run options need --scene."""

from __future__ import annotations

import shutil
import subprocess
from pathlib import Path

import pytest

from secrun.cli import main
from secrun.fsm import compile_file
from tests.support.cli import secrun_script
from tests.support.data import REPO as ROOT

ACTIONS = sorted((ROOT / "actions").glob("*.yaml"))


def _state_rows(out: str) -> dict[str, list[str]]:
    """The table's first line of each state: its cells, without the frame."""
    rows = {}
    for line in out.splitlines():
        cells = [c.strip() for c in line.strip().strip("│").split("│")]
        if cells and cells[0].startswith("S") and cells[0][1:].isdigit():
            rows[cells[0]] = cells[1:]
    return rows


@pytest.mark.parametrize("path", ACTIONS, ids=lambda p: p.stem)
def test_the_machine_is_printed_as_a_table(
    path: Path, capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.setenv("COLUMNS", "200")  # wide enough that no output label wraps
    m = compile_file(path)
    assert main([str(path)]) == 0
    out = capsys.readouterr().out
    rows = _state_rows(out)
    assert list(rows) == list(m.states)
    for i, name in enumerate(m.states):
        expected = [m.columns[i][r].value if m.mask[r] else "-" for r in range(6)]
        assert rows[name][:6] == expected
        if m.outputs[i]:
            assert rows[name][6] == m.outputs[i][0].label
        for primitive in m.outputs[i]:
            assert primitive.label in out
    constants = ", ".join(f"R{r + 1} = {m.columns[0][r].value}" for r in m.constant_rows) or "none"
    assert f"constant (must hold throughout): {constants}" in out


def test_run_options_without_a_scene_are_a_usage_error(capsys: pytest.CaptureFixture[str]) -> None:
    assert main([str(ROOT / "actions" / "put_on.yaml"), "--trace", "out.jsonl", "--viewer"]) == 2
    assert "--trace, --viewer apply only to a run: add --scene" in capsys.readouterr().err


@pytest.mark.parametrize(
    ("argv", "message"),
    [
        (["missing.yaml"], "missing.yaml: no such action file"),
        (["actions/put_on.yaml", "--seed", "-3"], "-3 is negative"),
        (["actions/put_on.yaml", "--retry", "two"], "'two' is not a whole number"),
        (["actions/put_on.yaml", "--scene", "nowhere.yaml"], "--scene nowhere.yaml: no such scene file"),
        (["actions/put_on.yaml", "--scene", "--record", "out.avi"], "must end in .mp4 or .gif"),
    ],
)
def test_bad_input_exits_2_with_one_line(
    argv: list[str], message: str, capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.chdir(ROOT)
    assert main(argv) == 2
    err = capsys.readouterr().err
    # In-process an exception would propagate out of main() and fail the test; here the point is that the
    # refusal is a single line naming the fault.
    assert message in err and len(err.strip().splitlines()) == 1, err


def test_an_invalid_action_is_a_located_error(tmp_path: Path) -> None:
    """Through the console script, so that a traceback on stderr would show (in-process it would raise)."""
    good = "obj2-place: T T T T T"
    text = (ROOT / "actions" / "put_on.yaml").read_text()
    assert text.count(good) == 1, f"put_on.yaml has no single {good!r} row to break"
    before, after = text.split(good)
    line = before.count("\n") + 1
    col = len(before) - before.rfind("\n") + len("obj2-place: ")  # 1-based column of the row's value
    bad = tmp_path / "put_on.yaml"
    bad.write_text(before + "obj2-place: T T X T T" + after)
    result = subprocess.run(
        [secrun_script(), str(bad)], capture_output=True, text=True, timeout=120, check=False, cwd=ROOT
    )
    assert result.returncode == 2, result.stdout + result.stderr
    assert result.stdout == ""
    assert result.stderr.startswith(f"secrun: {bad}:{line}:{col}: bad-row: sec.obj2-place: "), result.stderr
    assert "'T T X T T' is not a SEC row" in result.stderr
    assert "Traceback" not in result.stderr and len(result.stderr.strip().splitlines()) == 1, result.stderr


def test_the_default_scene_is_looked_up_beside_the_action(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    action = tmp_path / "put_on.yaml"
    shutil.copy(ROOT / "actions" / "put_on.yaml", action)
    assert main([str(action), "--scene"]) == 2
    assert f"--scene {tmp_path / 'scenes' / 'put_on.yaml'}: no such scene file" in capsys.readouterr().err
