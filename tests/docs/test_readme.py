"""The README's set-up is exactly two commands; the one that is not the test run works.

The commands are the lines of the README's ```sh block: one installs and runs the main job, one installs
and runs the tests. Installing is left to CI (`.ci/run` on a clean checkout); here the part after the
install runs with the secrun installed beside this interpreter.
"""

from __future__ import annotations

import re
import shlex
import subprocess
import sys
from pathlib import Path

import pytest

from secrun.paths import ROOT

README = ROOT / "README.md"
BIN = Path(sys.executable).parent


def commands() -> list[str]:
    """The command lines of the README's ```sh blocks."""
    blocks = re.findall(r"^```sh\n(.*?)^```", README.read_text(), flags=re.MULTILINE | re.DOTALL)
    return [line.strip() for block in blocks for line in block.splitlines() if line.strip()]


def test_the_setup_is_two_commands() -> None:
    lines = commands()
    assert len(lines) == 2, lines
    main, tests = sorted(lines, key=lambda line: "pytest" in line)
    assert "secrun actions/put_on.yaml" in main
    assert "pytest" in tests
    for line in lines:
        assert re.search(r"pip install -e", line), f"{line!r} does not install the checkout"


def _main_job() -> list[list[str]]:
    """The main command's steps after the install, as argv lists, with the venv's bin/ for `.venv/bin/`."""
    main = next(line for line in commands() if "pytest" not in line)
    steps = [shlex.split(step) for step in main.split("&&")]
    runs = [argv for argv in steps if Path(argv[0]).name == "secrun"]
    assert runs, f"{main!r} never runs secrun"
    return [[str(BIN / "secrun"), *argv[1:]] for argv in runs]


def _main_job_or_why_not() -> list[list[str] | str]:
    """The parameters of the run test: the main job's steps, or why there are none (so the test fails,
    rather than vanishing, when the README loses its main command)."""
    try:
        return list(_main_job())
    except (OSError, StopIteration, AssertionError) as exc:
        return [f"the README has no main command to run: {exc!r}"]


@pytest.mark.parametrize("argv", _main_job_or_why_not())
def test_the_main_command_runs(argv: list[str] | str) -> None:
    assert isinstance(argv, list), argv
    result = subprocess.run(argv, cwd=ROOT, capture_output=True, text=True, timeout=600, check=False)
    assert result.returncode == 0, result.stdout + result.stderr
    assert "Traceback" not in result.stderr
    assert "put_on" in result.stdout


EXAMPLE = ROOT / "examples" / "test_put_on_faults.py"


def test_the_example_test_file_is_the_one_the_readme_shows() -> None:
    blocks = re.findall(r"^```python\n(.*?)^```", README.read_text(), flags=re.MULTILINE | re.DOTALL)
    assert EXAMPLE.read_text() in blocks, "README's example test differs from examples/test_put_on_faults.py"


def test_the_example_test_file_passes_as_a_user_runs_it() -> None:
    """With the plugin the installed secrun registers (no conftest), from the repository root."""
    result = subprocess.run(
        [sys.executable, "-m", "pytest", "-q", "-p", "no:xdist", "-p", "no:cacheprovider", str(EXAMPLE)],
        cwd=ROOT,
        capture_output=True,
        text=True,
        timeout=600,
        check=False,
    )
    assert result.returncode == 0, result.stdout + result.stderr
    tests = len(re.findall(r"^def test_", EXAMPLE.read_text(), flags=re.MULTILINE))
    assert f"{tests} passed" in result.stdout, result.stdout


def _into(arg: str, folder: Path) -> str:
    """A command's argument with every file it writes moved into ``folder`` and inputs made absolute."""
    if arg.endswith((".jsonl", ".png")):
        return str(folder / Path(arg).name)
    return str(ROOT / arg) if arg.startswith("actions/") else arg


def test_the_failure_picture_is_made_by_the_commands_beside_it(tmp_path: Path) -> None:
    text = README.read_text()
    section = text[text.index("## Failure injection") :]
    block = re.search(r"^```text\n(.*?)^```", section, flags=re.MULTILINE | re.DOTALL)
    assert block is not None
    lines = [shlex.split(line) for line in block.group(1).splitlines() if line.strip()]
    assert [argv[:2] for argv in lines] == [["secrun", "actions/put_on.yaml"], ["secrun", "plot"]]
    picture = lines[1][lines[1].index("-o") + 1]
    assert (ROOT / picture).is_file() and f"]({picture})" in section, "the README shows the picture made"
    # The run fails (the fault is the point: exit 1), the picture is written (exit 0).
    for argv, code in zip(lines, (1, 0), strict=True):
        argv = [str(BIN / "secrun"), *(_into(a, tmp_path) for a in argv[1:])]
        result = subprocess.run(argv, capture_output=True, text=True, timeout=600, check=False)
        assert result.returncode == code and "Traceback" not in result.stderr, result.stdout + result.stderr
    assert (tmp_path / Path(picture).name).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_the_readmes_task_and_parse_commands_do_what_it_says(tmp_path: Path) -> None:
    """The README's "Chained tasks" block, run: the task succeeds in all six steps, step 4 of its trace draws,
    and the parse finds the hand and recognises every step."""
    text = README.read_text()
    section = text.split("## Chained tasks, and parsing them back", 1)[1]
    block = section.split("```text\n", 1)[1].split("```")[0]
    lines = [line.split("  ")[0] for line in block.splitlines() if line.startswith("secrun ")]
    assert lines == [
        "secrun task tidy_table --trace tidy.jsonl",
        "secrun plot tidy.jsonl --step 4 -o hide.png",
        "secrun parse tidy.jsonl",
    ]
    outputs = []
    for line in lines:
        done = subprocess.run(
            [str(BIN / "secrun"), *shlex.split(line)[1:]], cwd=tmp_path, capture_output=True, text=True
        )
        assert done.returncode == 0, done.stderr
        outputs.append(done.stdout)
    assert "6 of 6 succeeded: put_on → take_down → push" in outputs[0]
    assert (tmp_path / "hide.png").read_bytes().startswith(b"\x89PNG")
    assert "manipulator 1 (hand)" in outputs[2]
    assert "recognition 6 of 6 steps (100 %)" in outputs[2]
    assert block.rstrip().splitlines()[-1] in outputs[2]  # the README's closing line is the one printed
