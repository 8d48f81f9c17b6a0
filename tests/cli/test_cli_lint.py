"""`secrun lint` end to end, through the installed console script: exit codes, output, safety."""

from __future__ import annotations

import json
import re
import shutil
import subprocess
import time
from pathlib import Path

import pytest

from secrun.paths import ACTIONS, ROOT
from secrun.spec import lint_file
from tests.support.cli import secrun_script
from tests.support.data import INVALID

FIXTURES = sorted(INVALID.glob("*.y*ml"))
LOCATED = re.compile(r"^(?P<path>.+?):(?P<line>\d+):(?P<col>\d+): (?P<code>[a-z-]+): (?P<message>.+)$")


def lint(*args: str, cwd: Path = ROOT) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [secrun_script(), "lint", *args], cwd=cwd, capture_output=True, text=True, timeout=120, check=False
    )


def test_the_library_lints_clean() -> None:
    """Actions, their scenes and the tasks, with no error and no warning (a warning is a fault to fix)."""
    result = lint("--strict", str(ACTIONS))
    assert result.returncode == 0, result.stdout + result.stderr
    assert result.stdout == ""
    assert "0 finding(s)" in result.stderr and "warning" not in result.stderr
    files = [len(list(folder.glob("*.yaml"))) for folder in (ACTIONS, ACTIONS / "scenes", ACTIONS / "tasks")]
    assert f"{sum(files)} file(s) checked" in result.stderr


def test_invalid_fixtures_give_one_located_line_per_fault() -> None:
    result = lint(str(INVALID))
    assert result.returncode == 1, result.stderr
    lines = result.stdout.splitlines()
    assert len(lines) == len(FIXTURES), result.stdout
    located = [LOCATED.match(line) for line in lines]
    assert all(located), [line for line, m in zip(lines, located, strict=True) if not m]
    assert sorted(Path(m["path"]).name for m in located if m) == sorted(p.name for p in FIXTURES)
    assert "Traceback" not in result.stderr


def test_json_format() -> None:
    result = lint("--format", "json", str(INVALID))
    assert result.returncode == 1
    report = json.loads(result.stdout)
    assert report["files"] == len(FIXTURES)
    assert len(report["findings"]) == len(FIXTURES)
    first = report["findings"][0]
    assert set(first) == {"path", "line", "col", "code", "severity", "message"}
    assert {f["severity"] for f in report["findings"]} == {"error"}
    assert isinstance(first["line"], int) and first["line"] >= 1
    clean = json.loads(lint("--format", "json", str(ACTIONS)).stdout)
    assert clean["findings"] == [] and clean["files"] >= 10


def test_missing_path_exits_2_with_one_line() -> None:
    result = lint(str(ACTIONS / "no_such_action.yaml"))
    assert result.returncode == 2
    assert result.stdout == ""
    assert result.stderr.strip().count("\n") == 0
    assert "no_such_action.yaml: no such file or directory" in result.stderr


def test_no_path_is_a_usage_error() -> None:
    result = lint()
    assert result.returncode == 2
    assert "Traceback" not in result.stderr


def test_bad_format_is_a_usage_error() -> None:
    result = lint("--format", "xml", str(ACTIONS))
    assert result.returncode == 2
    assert "Traceback" not in result.stderr


@pytest.mark.skipif(not Path("/proc/self/mem").is_file(), reason="needs a file that cannot be read")
def test_unreadable_file_exits_2() -> None:
    # /proc/self/mem is a regular file whose plain read fails (EIO), even for root.
    result = lint("/proc/self/mem")
    assert result.returncode == 2
    assert "unreadable" in result.stdout


def test_python_tag_runs_nothing(tmp_path: Path) -> None:
    shutil.copy(INVALID / "error_python_tag.yaml", tmp_path)
    result = lint("error_python_tag.yaml", cwd=tmp_path)
    assert result.returncode == 1
    assert "unsafe-tag" in result.stdout
    assert not (tmp_path / "pwned").exists()
    assert sorted(p.name for p in tmp_path.iterdir()) == ["error_python_tag.yaml"]


def test_billion_laughs_is_rejected_fast() -> None:
    start = time.perf_counter()
    (finding,) = lint_file(INVALID / "error_billion_laughs.yaml")
    elapsed = time.perf_counter() - start
    assert finding.code == "too-large"
    # Expanded, the bomb is 10^10 strings (hours of work): refused at the node limit, it takes well under a
    # second. The bound is loose on purpose, so a loaded CI machine never fails it (speed: bench/lint.py).
    assert "20000 nodes" in finding.message
    assert elapsed < 10.0, f"took {elapsed:.3f} s"


def test_folders_lint_scenes_as_scenes_and_tasks_as_tasks(tmp_path: Path) -> None:
    shutil.copy(ACTIONS / "put_on.yaml", tmp_path)
    for sub in ("scenes", "tasks"):
        (tmp_path / sub).mkdir()
        (tmp_path / sub / "broken.yaml").write_text("action: put_on\nobjects: {}\nnot: a scene key\n")
    (tmp_path / "scenes" / "put_on.yaml").write_text(
        "action: put_on\n"
        "objects:\n"
        "  tool:  {name: hand, shape: hand}\n"
        "  obj1:  {name: cup, shape: cylinder, size: [0.05, 0.08], pose: {pos: [0.52, -0.12]},\n"
        "          capabilities: [graspable]}\n"
        "  place: {name: table, shape: table}\n"
    )
    (tmp_path / "more").mkdir()
    shutil.copy(INVALID / "error_bad_row.yaml", tmp_path / "more")
    result = lint(str(tmp_path))
    assert result.returncode == 1
    found = [LOCATED.match(line) for line in result.stdout.splitlines()]
    assert [(Path(m["path"]).parent.name, Path(m["path"]).name, m["code"]) for m in found if m] == [
        ("more", "error_bad_row.yaml", "bad-row"),
        ("scenes", "broken.yaml", "unknown-key"),  # read with the scene model: its keys are listed
        ("scenes", "put_on.yaml", "unbound-role"),  # and checked against put_on beside the scenes folder
        *[("tasks", "broken.yaml", "missing-key")] * 3,  # read with the task model: name, scene, steps
        *[("tasks", "broken.yaml", "unknown-key")] * 3,
    ]
    assert "valid keys: action, description, objects" in result.stdout
    assert "valid keys: name, description, scene, steps" in result.stdout
    assert "5 file(s) checked" in result.stderr


def test_pre_commit_hook_lints_the_actions_scenes_and_tasks() -> None:
    import yaml

    (hook,) = [
        h for h in yaml.safe_load((ROOT / ".pre-commit-hooks.yaml").read_text()) if h["id"] == "secrun-lint"
    ]
    assert hook["entry"] == "secrun lint"

    def selected(path: str) -> bool:
        return bool(re.search(hook["files"], path)) and not re.search(hook.get("exclude", "^$"), path)

    assert selected("actions/put_on.yaml") and selected("actions/more/x.yml")
    assert selected("actions/scenes/put_on.yaml") and selected("actions/tasks/breakfast.yaml")
    assert not selected("tests/data/invalid/error_bad_row.yaml")
    # pre-commit passes the selected files as arguments to the entry.
    files = [
        str(p.relative_to(ROOT))
        for p in sorted(ACTIONS.rglob("*.yaml"))
        if selected(str(p.relative_to(ROOT)))
    ]
    assert len(files) >= 20
    result = lint("--strict", *files)
    assert result.returncode == 0, result.stdout + result.stderr
