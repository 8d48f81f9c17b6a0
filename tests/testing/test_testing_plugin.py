"""A user's failure-injection test names its actions as the user sees them, and a mismatch says why.

The fixtures (``secrun_run``, ``secrun_machine``) and :func:`secrun.testing.run_action` take a shipped action
by name or a path from the test file's folder (never pytest's rootdir or the working folder, even where a file
of the same name lies there). The resolution is tested here in-process; what a user sees is tested by running
pytest on a project of its own (a test file in a subfolder, its action beside it, a decoy of the same name at
the project's root): the tests meant to pass pass, and the failures print the diagnosis with no secrun source.
"""

from __future__ import annotations

import re
import subprocess
import sys
from pathlib import Path

import pytest

from secrun.paths import ACTIONS, SCENES, shipped_actions
from secrun.testing import NoSuchFile
from secrun.testing.locate import RunningTest, find_action, find_scene, running_test


def _own_action(folder: Path, name: str) -> Path:
    """put_on and its scene copied into ``folder`` under another name (the file names must agree)."""
    (folder / "scenes").mkdir(parents=True, exist_ok=True)
    action = (ACTIONS / "put_on.yaml").read_text().replace("\nname: put_on\n", f"\nname: {name}\n")
    scene = (SCENES / "put_on.yaml").read_text().replace("\naction: put_on\n", f"\naction: {name}\n")
    assert f"name: {name}" in action and f"action: {name}" in scene
    (folder / f"{name}.yaml").write_text(action)
    (folder / "scenes" / f"{name}.yaml").write_text(scene)
    return folder / f"{name}.yaml"


# -- the resolution, in-process ------------------------------------------------------------------------------


def test_the_plugin_tells_the_helpers_which_test_is_running() -> None:
    test = running_test()
    assert test is not None and test.file == Path(__file__).resolve()


def test_a_relative_path_is_taken_from_the_test_files_folder_before_the_rootdir_or_the_cwd(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    beside = _own_action(tmp_path / "tests" / "sub", "mine")
    (tmp_path / "mine.yaml").write_text("not: an action\n")  # the same relative path under rootdir and cwd
    monkeypatch.chdir(tmp_path)
    test = RunningTest(tmp_path / "tests" / "sub" / "test_mine.py", tmp_path)
    assert find_action("mine.yaml", test) == beside
    assert find_action(beside, test) == beside  # an absolute path is itself
    assert find_scene(None, beside, test) == beside.parent / "scenes" / "mine.yaml"
    assert find_scene("scenes/mine.yaml", beside, test) == beside.parent / "scenes" / "mine.yaml"


def test_a_shipped_name_is_the_shipped_action_unless_a_file_of_that_name_is_beside_the_test(
    tmp_path: Path,
) -> None:
    test = RunningTest(tmp_path / "test_x.py", tmp_path)
    assert find_action("put_on", test) == ACTIONS / "put_on.yaml"
    (tmp_path / "put_on").write_text("name: put_on\n")
    assert find_action("put_on", test) == tmp_path / "put_on"  # as `secrun put_on` takes a local file


def test_outside_a_test_a_relative_path_is_taken_from_the_working_folder(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.setattr("secrun.testing.locate._running", None)
    monkeypatch.chdir(_own_action(tmp_path, "mine").parent)
    assert find_action("mine.yaml").resolve() == (tmp_path / "mine.yaml").resolve()
    assert find_action("put_on") == ACTIONS / "put_on.yaml"
    with pytest.raises(NoSuchFile, match=r"is no file \(a relative path is taken from the working folder\)"):
        find_action("nowhere.yaml")


@pytest.mark.parametrize("name", ["put_onn", "put_on.yml", "sub/put_on.yaml", "actions"])
def test_a_name_that_is_no_action_says_what_was_tried_and_the_shipped_names(
    tmp_path: Path, name: str
) -> None:
    (tmp_path / "actions").mkdir()
    test = RunningTest(tmp_path / "test_x.py", tmp_path)
    with pytest.raises(NoSuchFile) as caught:
        find_action(name, test)
    message = str(caught.value)
    assert message.startswith(f"action {name!r}: ")
    assert f"{tmp_path / name} is " in message and "test_x.py" in message
    assert ", ".join(shipped_actions()) in message
    assert ("not a shipped action" in message) == ("/" not in name and "." not in name)
    assert "\n" not in message


def test_a_path_found_under_the_rootdir_instead_says_how_to_name_it_from_the_test(tmp_path: Path) -> None:
    elsewhere = _own_action(tmp_path / "actions", "mine")
    test = RunningTest(tmp_path / "tests" / "sub" / "test_x.py", tmp_path)
    with pytest.raises(NoSuchFile, match=re.escape(f"{elsewhere} exists: from the test file it is '../../")):
        find_action("actions/mine.yaml", test)


def test_an_action_without_a_scene_of_its_own_says_where_its_scene_was_looked_for(tmp_path: Path) -> None:
    action = _own_action(tmp_path, "mine")
    (tmp_path / "scenes" / "mine.yaml").unlink()
    test = RunningTest(tmp_path / "test_x.py", tmp_path)
    with pytest.raises(NoSuchFile, match=r"mine.yaml has no scene of its own: .*scenes/mine.yaml is no file"):
        find_scene(None, action, test)
    with pytest.raises(NoSuchFile, match=re.escape(f"scene 'other.yaml': {tmp_path / 'other.yaml'} is no")):
        find_scene("other.yaml", action, test)


# -- what a user sees: pytest run on a project of its own ----------------------------------------------------

#: The user's test file, in tests/sub/ beside its action my_put_on.yaml; the ``test_fails_*`` must fail.
USER_TESTS = """
from pathlib import Path

from secrun.testing import assert_fails, assert_succeeds, run_action


def test_passes_the_fixture_runs_the_action_beside_the_test(secrun_run):
    run = secrun_run("my_put_on.yaml")
    assert_succeeds(run)
    assert run.trace.name == "my_put_on-1.jsonl" and run.trace.is_file()


def test_passes_the_machine_fixture_takes_a_path_a_shipped_name_and_an_absolute_path(secrun_machine):
    assert secrun_machine("my_put_on.yaml").name == "my_put_on"
    assert secrun_machine("put_on").name == "put_on"
    assert secrun_machine(Path(__file__).parent / "my_put_on.yaml").name == "my_put_on"


def test_fails_the_state_asserted_is_not_where_the_knock_is_caught(tmp_path):
    run = run_action("my_put_on.yaml", inject=["knock@S3:role=obj2,after=1"], trace=tmp_path / "knock.jsonl")
    assert_fails(run, kind="constant_violation", state="S2", relation="obj2-place")


def test_fails_an_unknown_name_in_the_run_fixture(secrun_run):
    secrun_run("put_onn")


def test_fails_a_path_from_the_rootdir_in_the_machine_fixture(secrun_machine):
    secrun_machine("lib/my_put_on.yaml")
"""


@pytest.fixture(scope="module")
def user_session(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, str]:
    """The user's project and what ``pytest -v`` printed in it (run from the project's root)."""
    project = tmp_path_factory.mktemp("project")
    (project / "pyproject.toml").write_text("[tool.pytest.ini_options]\n")  # the rootdir: the project
    _own_action(project / "tests" / "sub", "my_put_on")
    (project / "tests" / "sub" / "test_mine.py").write_text(USER_TESTS)
    (project / "my_put_on.yaml").write_text("name: [a decoy that must never load\n")  # at rootdir and cwd
    _own_action(project / "lib", "my_put_on")
    argv = [sys.executable, "-m", "pytest", "-v", "-p", "no:xdist", "-p", "no:cacheprovider"]
    done = subprocess.run(argv, cwd=project, capture_output=True, text=True, timeout=600, check=False)
    return project, done.stdout + done.stderr


def _failure(output: str, test: str) -> str:
    """One failure's section of pytest's report."""
    section = re.search(rf"^_+ {test} _+\n(.*?)(?=^_{{3,}} |^=+ short test summary)", output, re.M | re.S)
    assert section is not None, output
    return section.group(1)


def test_the_users_tests_that_must_pass_pass_and_those_that_must_fail_fail(
    user_session: tuple[Path, str],
) -> None:
    _, output = user_session
    results = dict(re.findall(r"^tests/sub/test_mine\.py::(\w+) (PASSED|FAILED)", output, flags=re.M))
    names = re.findall(r"^def (test_\w+)", USER_TESTS, flags=re.M)
    assert results == {n: "FAILED" if n.startswith("test_fails") else "PASSED" for n in names}, output


def test_no_failure_shows_secruns_own_source(user_session: tuple[Path, str]) -> None:
    _, output = user_session
    failures = output[output.index("= FAILURES =") :]
    assert "secrun/" not in failures.replace("secrun.", ""), failures
    assert "def run(" not in failures and "raise " not in failures, failures


def test_a_failing_assert_fails_prints_the_whole_diagnosis_and_the_trace(
    user_session: tuple[Path, str],
) -> None:
    _, output = user_session
    shown = _failure(output, "test_fails_the_state_asserted_is_not_where_the_knock_is_caught")
    assert ">       assert_fails(run, kind=" in shown, shown
    errors = [line[8:] for line in shown.splitlines() if line.startswith("E   ")]
    assert errors[0] == "AssertionError: expected constant_violation in S2 on R6 r(obj2,place), but", shown
    assert errors[1].startswith("the action failed: constant_violation in S3 at "), shown
    assert any("R6 r(obj2,place): expected T, observed N (vision)" in e for e in errors), shown
    assert any(e.strip().startswith("fault knock@S3:role=obj2,after=1: onset ") for e in errors), shown
    trace = next(e.split()[1] for e in errors if e.strip().startswith("trace:"))
    assert trace.endswith("knock.jsonl") and Path(trace).is_file(), shown


def test_an_unknown_name_fails_the_test_with_what_was_tried_and_the_shipped_names(
    user_session: tuple[Path, str],
) -> None:
    project, output = user_session
    shown = _failure(output, "test_fails_an_unknown_name_in_the_run_fixture")
    (error,) = [line for line in shown.splitlines() if line.startswith("E   ")]
    assert (
        f"NoSuchFile: action 'put_onn': not a shipped action, and {project}/tests/sub/put_onn is no" in error
    )
    assert ", ".join(shipped_actions()) in error


def test_a_path_from_the_rootdir_says_how_to_name_it_from_the_test_file(
    user_session: tuple[Path, str],
) -> None:
    project, output = user_session
    shown = _failure(output, "test_fails_a_path_from_the_rootdir_in_the_machine_fixture")
    assert (
        f"{project}/lib/my_put_on.yaml exists: from the test file it is '../../lib/my_put_on.yaml'" in shown
    )
