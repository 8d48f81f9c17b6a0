"""The command line misused, through the console script: output files, pipes, signals and options.

Every misuse is a row of :data:`MISUSES`: the command, how it is run (plainly, with stdout closed, read one
line of, interrupted at a moment), its exit code and what its one line on stderr says. No row may print a
traceback or "Exception ignored", nor change an input. ``python -m tests.cli.test_cli_io`` prints the table.
"""

from __future__ import annotations

import importlib.metadata
import json
import os
import re
import signal
import subprocess
import sys
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import pytest

from secrun.cli import main, options
from secrun.cli.outputs import RUN_OPTIONS
from secrun.paths import ACTIONS, ROOT
from secrun.spec import Action
from tests.support.cli import SECRUN
from tests.support.data import INVALID
from tests.support.files import copy_put_on

PUT_ON = ACTIONS / "put_on.yaml"
NOISE = ("Traceback", "Exception ignored", "Error in", "Warning:")
LINUX = Path("/proc/self/status").is_file()


@dataclass(frozen=True)
class Misuse:
    """One way to misuse ``secrun``.

    Attributes:
        args: the arguments; ``{work}`` is a folder with copies of put_on, its scene, links to them and a
            trace (see :func:`make_work`).
        code: the exit code it must give.
        stderr: what its stderr must say (the whole of it, one line, unless ``lines`` is None).
        how: ``""`` run plainly; ``"stdout closed"`` with a stdout whose reader has gone; ``"stdout full"``
            onto /dev/full; ``"head -1"`` read one line of, then closed; ``"SIGINT start-up"`` (or
            ``SIGTERM``) a signal as soon as the process can take it, ``"... build"`` once MuJoCo is
            loaded, ``"... mid-run"`` after the first transition.
        lines: how many lines stderr has (None: any).
    """

    args: tuple[str, ...]
    code: int
    stderr: str
    how: str = ""
    lines: int | None = 1

    def shown(self) -> str:
        command = " ".join(["secrun", *self.args]).replace("{work}", "work").replace(f"{ROOT}/", "")
        return {
            "": command,
            "stdout closed": f"{command} >&-",
            "head -1": f"{command} | head -1",
            "stdout full": f"{command} > /dev/full",
        }.get(self.how, f"{command}  ({self.how.replace(' ', ' at ', 1)})")


PUT = "{work}/put_on.yaml"
SCENE = "--scene"
INTERRUPTED = "secrun: interrupted"
SEED = f"give a seed, {options.SEED_RANGE[0]} to {options.SEED_RANGE[1]}"
HEAVY = (
    "secrun: put_on failed (unexpected_change): In S2, while move(lifted) ran, R1 r(tool,obj1) became N "
    "(tactile) but the chain expects T"
)

MISUSES: list[Misuse] = [
    # Usage.
    Misuse((), 2, "usage: secrun ACTION.yaml", lines=None),
    Misuse(("--bogus",), 2, "secrun: error: unknown option --bogus; the options are -h, --help, --scene,"),
    Misuse((PUT, "--sede", "3"), 2, "secrun: error: unknown option --sede (did you mean --seed?)"),
    Misuse((PUT, "--sc"), 2, "secrun: error: unknown option --sc (did you mean --scene?)"),
    Misuse(("lint", "--bogus", "{work}"), 2, "secrun lint: error: unknown option --bogus; the options are"),
    Misuse(("graph", PUT, "-o", "{work}/g.svg", "--colour=red"), 2, "unknown option --colour"),
    Misuse(("bogus",), 2, "secrun: error: bogus: no such action file (nor a command: batch, compare, graph,"),
    Misuse(("{work}/missing.yaml",), 2, "secrun: error: {work}/missing.yaml: no such action file"),
    Misuse(("a" * 300 + ".yaml",), 2, "File name too long"),
    Misuse(("lint", "a" * 300), 2, "File name too long"),
    # Options that need --scene, and numbers.
    Misuse((PUT, "--seed", "3"), 2, "secrun: error: --seed applies only to a run: add --scene [SCENE]"),
    Misuse(
        (PUT, "--trace", "{work}/t.jsonl", "--seed", "3", "--retry", "1"),
        2,
        "secrun: error: --trace, --seed, --retry apply only to a run: add --scene [SCENE]",
    ),
    Misuse((PUT, SCENE, "--seed", "٣"), 2, f"'٣' is not a whole number; {SEED}"),
    Misuse((PUT, SCENE, "--seed", "+3"), 2, f"'+3' is not a whole number; {SEED}"),
    Misuse((PUT, SCENE, "--seed", "-3"), 2, f"-3 is negative; {SEED}"),
    Misuse((PUT, SCENE, "--seed", str(2**32)), 2, f"{2**32} is out of range; {SEED}"),
    Misuse((PUT, SCENE, "--retry", "11"), 2, "11 is out of range; give a number of re-runs, 0 to 10"),
    Misuse(("inject", PUT, "--seed", "٣"), 2, f"'٣' is not a whole number; {SEED}"),
    Misuse(("inject", PUT, "--jobs", "0"), 2, "0 is out of range; give a whole number of processes, 1 to 64"),
    Misuse((PUT, SCENE, "{work}/nowhere.yaml"), 2, "--scene {work}/nowhere.yaml: no such scene file"),
    Misuse((PUT, SCENE, "--record", "out.avi"), 2, "must end in .mp4 or .gif"),
    Misuse(
        (PUT, "--fps", "10", "--size", "64x48"), 2, "error: --fps, --size apply only to a run: add --scene"
    ),
    Misuse(
        (PUT, SCENE, "--fps", "10"), 2, "error: --fps applies only to a recording: add --record OUT.mp4|gif"
    ),
    Misuse((PUT, SCENE, "--record", "{work}/v.mp4", "--fps", "51"), 2, "51 is out of range; give frames per"),
    Misuse(
        (PUT, SCENE, "--record", "{work}/v.mp4", "--size", "321x240"), 2, "321x240 is odd; give WxH in even"
    ),
    Misuse((PUT, SCENE, "--record", "{work}/v.gif", "--size", "640"), 2, "'640' is not a size; give WxH"),
    Misuse((PUT, SCENE, "--viewer"), 2, "secrun: error: --viewer: no display to show it on (DISPLAY and"),
    Misuse(
        (PUT, SCENE, "--viewer", "--record", "{work}/v.mp4"), 2, "--viewer and --record: use one at a time"
    ),
    Misuse(("lint",), 2, "secrun lint: error: the following arguments are required: PATH"),
    Misuse(("lint", "{work}/nowhere"), 2, "secrun lint: error: {work}/nowhere: no such file or directory"),
    Misuse(("graph", PUT), 2, "the following arguments are required: -o/--output"),
    Misuse(("inject",), 2, "secrun inject: error: give ACTION files or folders (or --list)"),
    # Files written: never onto an input, into a folder that exists, and a write that fails is one line.
    Misuse(
        (PUT, SCENE, "--trace", PUT),
        2,
        f"cannot write the trace {PUT}: would overwrite the action file {PUT}",
    ),
    Misuse((PUT, SCENE, "--trace", "{work}/action-link.jsonl"), 2, "would overwrite the action file"),
    Misuse((PUT, SCENE, "--trace", "{work}/scene-hard-link.jsonl"), 2, "would overwrite the scene file"),
    Misuse((PUT, SCENE, "--trace", "{work}/no/t.jsonl"), 2, "the folder {work}/no does not exist"),
    Misuse(
        (PUT, SCENE, "--trace", "{work}"), 2, "cannot write the trace {work}: is a folder; give a file name"
    ),
    Misuse(
        (PUT, SCENE, "--trace", "/dev/full"), 2, "secrun: cannot write the trace /dev/full: No space left"
    ),
    Misuse(
        (PUT, SCENE, "--record", "{work}/action-link.mp4"),
        2,
        "cannot write the video {work}/action-link.mp4: would overwrite the action file",
    ),
    Misuse((PUT, SCENE, "--record", "{work}/no/v.gif"), 2, "the folder {work}/no does not exist"),
    Misuse(
        (PUT, SCENE, "--record", "{work}/v.mp4", "--trace", "{work}/v.mp4"),
        2,
        "cannot write the video {work}/v.mp4: it is also the trace",
    ),
    Misuse(
        (PUT, SCENE, "--record", "{work}/full.mp4", "--size", "64x48"),
        2,
        "secrun: cannot write the video {work}/full.mp4: ffmpeg stopped writing it",
    ),
    Misuse(
        (PUT, SCENE, "--record", "{work}/full.gif", "--size", "64x48"),
        2,
        "secrun: cannot write the video {work}/full.gif: No space left on device",
    ),
    Misuse(("graph", PUT, "-o", "{work}/action-link.svg"), 2, "would overwrite the action file"),
    Misuse(("graph", PUT, "-o", "{work}/no/g.svg"), 2, "-o {work}/no/g.svg: the folder {work}/no does not"),
    Misuse(("graph", PUT, "-o", "{work}/full.svg"), 2, "{work}/full.svg: cannot write: No space left"),
    Misuse(("graph", PUT, "-o", "{work}/g.txt"), 2, "cannot write '.txt'; choose .svg, .png, .dot"),
    Misuse(("plot", "{work}/trace.jsonl", "-o", "{work}/trace-link.png"), 2, "would overwrite the trace"),
    Misuse(("plot", "{work}/nowhere.jsonl", "-o", "{work}/p.png"), 2, "nowhere.jsonl: no such trace file"),
    Misuse(
        ("plot", "{work}/old.jsonl", "-o", "{work}/p.png"),
        2,
        "secrun: {work}/old.jsonl:1:1: old-trace: its first line is not a `header` record",
    ),
    Misuse((PUT, SCENE), 2, "cannot write to stdout: No space left on device", how="stdout full"),
    # A failure says why on stderr too, in one line.
    Misuse(("{work}/heavy/put_on.yaml", SCENE), 1, HEAVY),
    Misuse(("lint", str(INVALID)), 1, "file(s) checked,"),
    # A reader that goes away is no failure: the status is the command's.
    Misuse(("--help",), 0, "", how="stdout closed", lines=0),
    Misuse(("lint", "{work}"), 0, "4 file(s) checked, 0 finding(s) in 0 file(s)", how="stdout closed"),
    Misuse(("lint", str(INVALID)), 1, "file(s) checked,", how="stdout closed"),
    Misuse(("lint", str(INVALID)), 1, "file(s) checked,", how="head -1"),
    Misuse((PUT,), 0, "", how="stdout closed", lines=0),
    Misuse((PUT, SCENE), 0, "", how="stdout closed", lines=0),
    Misuse((PUT, SCENE, "--trace", "{work}/run.jsonl"), 0, "", how="head -1", lines=0),
    Misuse(("{work}/heavy/put_on.yaml", SCENE), 1, HEAVY, how="head -1"),
    Misuse(("inject", "--list"), 0, "", how="stdout closed", lines=0),
    Misuse(("graph", PUT, "-o", "{work}/g.svg"), 0, "", how="stdout closed", lines=0),
    Misuse(("plot", "{work}/trace.jsonl", "-o", "{work}/p.png"), 0, "", how="stdout closed", lines=0),
    # Signals, at any moment: one line, 130 or 143.
    Misuse((PUT,), 130, INTERRUPTED, how="SIGINT start-up"),
    Misuse((PUT, SCENE), 143, INTERRUPTED, how="SIGTERM start-up"),
    Misuse((PUT, SCENE, "--trace", "{work}/int.jsonl"), 130, INTERRUPTED, how="SIGINT build"),
    Misuse((PUT, SCENE, "--trace", "{work}/int.jsonl"), 130, INTERRUPTED, how="SIGINT mid-run"),
    Misuse((PUT, SCENE, "--trace", "{work}/term.jsonl"), 143, INTERRUPTED, how="SIGTERM mid-run"),
    Misuse((PUT, SCENE, "--record", "{work}/int.mp4"), 130, INTERRUPTED, how="SIGINT mid-run"),
    Misuse(("lint", str(ACTIONS)), 130, INTERRUPTED, how="SIGINT start-up"),
    Misuse(("graph", PUT, "-o", "{work}/g.svg"), 143, INTERRUPTED, how="SIGTERM start-up"),
    Misuse(("plot", "{work}/trace.jsonl", "-o", "{work}/p.png"), 130, INTERRUPTED, how="SIGINT start-up"),
    Misuse(("inject", "--list"), 130, INTERRUPTED, how="SIGINT start-up"),
]


def make_work(folder: Path) -> Path:
    """put_on and its scene, in heavy/ a cup too heavy to lift, links to the inputs, a trace, an old trace."""
    copy_put_on(folder)
    (folder / "heavy").mkdir()
    copy_put_on(folder / "heavy", ("mass: 0.15", "mass: 12.0"))
    (folder / "action-link.jsonl").symlink_to(folder / "put_on.yaml")
    (folder / "action-link.svg").symlink_to(folder / "put_on.yaml")
    os.link(folder / "scenes" / "put_on.yaml", folder / "scene-hard-link.jsonl")
    (folder / "full.svg").symlink_to("/dev/full")
    (folder / "action-link.mp4").symlink_to(folder / "put_on.yaml")
    for video in ("full.mp4", "full.gif"):
        (folder / video).symlink_to("/dev/full")
    assert main([str(folder / "put_on.yaml"), "--scene", "--trace", str(folder / "trace.jsonl")]) == 0
    os.link(folder / "trace.jsonl", folder / "trace-link.png")
    # A trace as secrun wrote them before format 2: no header, the start record first.
    lines = (folder / "trace.jsonl").read_text().splitlines(keepends=True)
    (folder / "old.jsonl").write_text("".join(line for line in lines[1:] if '"snapshot"' not in line))
    return folder


def _inputs(work: Path) -> dict[str, bytes]:
    return {
        p.name: p.read_bytes()
        for p in (work / "put_on.yaml", work / "scenes/put_on.yaml", work / "trace.jsonl")
    }


def _handlers_installed(pid: int) -> bool:
    """secrun has installed its handlers: it catches SIGTERM (a bare Python catches only SIGINT)."""
    try:
        status = Path(f"/proc/{pid}/status").read_text()
    except OSError:
        return False
    caught = int(re.search(r"^SigCgt:\s*([0-9a-f]+)", status, re.MULTILINE)[1], 16)  # type: ignore[index]
    return bool(caught >> (signal.SIGTERM - 1) & 1)


def _mujoco_loaded(pid: int) -> bool:
    try:
        return "mujoco" in Path(f"/proc/{pid}/maps").read_text()
    except OSError:
        return False


def _wait_for(condition: Callable[[int], bool], pid: int, timeout: float = 60.0) -> None:
    deadline = time.monotonic() + timeout
    while not condition(pid):
        assert time.monotonic() < deadline, f"{condition} never held"
        time.sleep(0.001)


def run(misuse: Misuse, work: Path) -> tuple[int, str]:
    """Runs ``misuse`` as it says, with no display (as CI has none); its exit code and stderr."""
    argv = [SECRUN, *(a.replace("{work}", str(work)) for a in misuse.args)]
    env = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY")}
    how = misuse.how
    if how in ("", "stdout full"):
        with open("/dev/full" if how else os.devnull, "w") as out:
            done = subprocess.run(
                argv,
                cwd=ROOT,
                env=env,
                stdout=out,
                stderr=subprocess.PIPE,
                text=True,
                timeout=120,
                check=False,
            )
        return done.returncode, done.stderr
    if how == "stdout closed":
        reader, writer = os.pipe()
        os.close(reader)  # gone before secrun writes a byte
        proc = subprocess.Popen(argv, cwd=ROOT, env=env, stdout=writer, stderr=subprocess.PIPE, text=True)
        os.close(writer)
        _, err = proc.communicate(timeout=120)
        return proc.returncode, err
    proc = subprocess.Popen(
        argv, cwd=ROOT, env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True
    )
    assert proc.stdout is not None
    if how == "head -1":
        proc.stdout.readline()
        proc.stdout.close()
    else:
        name, moment = how.split()
        if moment == "mid-run":
            while "→" not in proc.stdout.readline():
                assert proc.poll() is None, "the run ended before its first transition"
        else:
            _wait_for(_handlers_installed if moment == "start-up" else _mujoco_loaded, proc.pid)
        proc.send_signal(getattr(signal, name))
    _, err = proc.communicate(timeout=120)
    return proc.returncode, err


@pytest.fixture(scope="module")
def work(tmp_path_factory: pytest.TempPathFactory) -> Path:
    return make_work(tmp_path_factory.mktemp("work"))


@pytest.mark.skipif(not LINUX, reason="signal moments are read from /proc; /dev/full")
@pytest.mark.parametrize("misuse", MISUSES, ids=lambda m: m.shown())
def test_misuse_gives_its_code_and_one_line(misuse: Misuse, work: Path) -> None:
    before = _inputs(work)
    code, err = run(misuse, work)
    expected = misuse.stderr.replace("{work}", str(work))
    assert code == misuse.code, err
    assert expected in err, err
    assert not any(noise in err for noise in NOISE), err
    if misuse.lines is not None:
        assert len(err.splitlines()) == misuse.lines, err
    assert _inputs(work) == before, "an input of the command was changed"
    for trace in ("int.jsonl", "term.jsonl", "run.jsonl"):
        if (work / trace).exists():
            _assert_whole_lines(work / trace)
    if misuse.how == "head -1" and "run.jsonl" in " ".join(misuse.args):
        assert list(_records(work / "run.jsonl"))[-1]["event"] == "summary", "the run went on to its end"


def _records(path: Path) -> list[dict[str, object]]:
    return [json.loads(line) for line in path.read_text().splitlines()]


def _assert_whole_lines(path: Path) -> None:
    """The trace ends on a whole line, and every line is a JSON record."""
    text = path.read_text()
    assert text == "" or text.endswith("\n"), f"{path} ends mid-line"
    _records(path)


@pytest.mark.skipif(not LINUX, reason="RLIMIT_FSIZE")
def test_a_write_error_mid_run_stops_it_and_the_trace_ends_on_a_whole_line(
    work: Path, tmp_path: Path
) -> None:
    """A trace may grow to 3000 bytes only (RLIMIT_FSIZE): the write that crosses it fails mid-line."""
    trace = tmp_path / "cut.jsonl"
    limited = (
        "import os, resource, sys; resource.setrlimit(resource.RLIMIT_FSIZE, (3000, 3000)); "
        "os.execv(sys.argv[1], sys.argv[1:])"
    )
    argv = [
        sys.executable,
        "-c",
        limited,
        SECRUN,
        str(work / "put_on.yaml"),
        "--scene",
        "--trace",
        str(trace),
    ]
    done = subprocess.run(argv, cwd=ROOT, capture_output=True, text=True, timeout=120, check=False)
    assert done.returncode == 2, done.stderr
    assert done.stderr == f"secrun: cannot write the trace {trace}: File too large\n"
    _assert_whole_lines(trace)
    assert 0 < trace.stat().st_size <= 3000 and trace.stat().st_size < (work / "trace.jsonl").stat().st_size


def test_the_trace_is_checked_before_the_scene_is_built(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    """Its folder missing is found first, though the scene (out of reach) would fail once built."""
    action = copy_put_on(tmp_path, ("pose: {pos: [0.52, -0.12]}", "pose: {pos: [1.30, -0.12]}"))
    trace = tmp_path / "no" / "t.jsonl"
    assert main([str(action), "--scene", "--trace", str(trace)]) == 2
    err = capsys.readouterr().err
    assert err == f"secrun: error: cannot write the trace {trace}: the folder {trace.parent} does not exist\n"
    assert not trace.parent.exists(), "the folder was created"


@pytest.mark.skipif(not LINUX, reason="child processes are read from /proc")
def test_interrupting_a_suite_ends_its_workers() -> None:
    proc = subprocess.Popen(
        [SECRUN, "inject", str(ACTIONS / "poke.yaml"), "--all", "--jobs", "2"],
        cwd=ROOT,
        stdout=subprocess.DEVNULL,
        stderr=subprocess.PIPE,
        text=True,
    )

    def workers(pid: int) -> list[int]:
        try:
            return [int(c) for c in Path(f"/proc/{pid}/task/{pid}/children").read_text().split()]
        except OSError:
            return []

    def running(pid: int) -> bool:
        return len(workers(pid)) >= 2  # the resource tracker and at least one worker

    _wait_for(running, proc.pid, timeout=120)
    children = workers(proc.pid)
    time.sleep(0.5)
    proc.send_signal(signal.SIGINT)
    _, err = proc.communicate(timeout=60)
    assert proc.returncode == 130 and err == "secrun: interrupted\n", err
    deadline = time.monotonic() + 10
    while any(_alive(pid) for pid in children):
        assert time.monotonic() < deadline, "a worker outlived secrun"
        time.sleep(0.05)


def _alive(pid: int) -> bool:
    """Running, or asleep: not gone, and not a zombie waiting for a parent that reaps it."""
    try:
        return Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0] != "Z"
    except OSError:
        return False


def test_the_console_script_is_the_module_that_sets_up_signals_first() -> None:
    """An interrupt while the command is imported happens before secrun.cli.main runs."""
    scripts = re.search(
        r"^\[project\.scripts\]\n(?:#.*\n)*secrun = \"(.*)\"$", (ROOT / "pyproject.toml").read_text(), re.M
    )
    declared = scripts[1] if scripts else None
    assert declared == "secrun.cli.__main__:main"
    (installed,) = importlib.metadata.entry_points(group="console_scripts", name="secrun")
    assert installed.value == declared, "reinstall: pip install -e ."


@pytest.mark.parametrize("module", ["secrun", "secrun.cli"])
def test_python_dash_m_is_the_console_script(module: str, tmp_path: Path) -> None:
    """``python -m secrun`` (for a venv whose scripts are not on the PATH) behaves as ``secrun``: a broken
    file is a located finding and exit 1 (lint findings), a clean one lints to exit 0."""
    bad = tmp_path / "bad.yaml"
    bad.write_text("name: x\nroles: [\n")
    run = [sys.executable, "-m", module, "lint"]
    found = subprocess.run([*run, str(bad)], capture_output=True, text=True, timeout=120, check=False)
    assert found.returncode == 1, found.stderr
    assert f"{bad}:" in found.stdout + found.stderr
    assert "Traceback" not in found.stderr
    clean = subprocess.run(
        [*run, str(ACTIONS / "put_on.yaml")], capture_output=True, text=True, timeout=120, check=False
    )
    assert clean.returncode == 0, clean.stdout + clean.stderr


_WARNS = (
    "import numpy, warnings; from secrun.cli.__main__ import quiet_warnings; quiet_warnings(); "
    "numpy.array([1.0]) / 0; warnings.warn('a library deprecates something', DeprecationWarning)"
)


@pytest.mark.parametrize(("flags", "shown"), [((), False), (("-W", "default"), True)])
def test_no_python_or_numpy_warning_reaches_the_user_unless_asked_for(
    flags: tuple[str, ...], shown: bool
) -> None:
    env = {k: v for k, v in os.environ.items() if k != "PYTHONWARNINGS"}
    done = subprocess.run(
        [sys.executable, *flags, "-c", _WARNS],
        capture_output=True,
        text=True,
        env=env,
        check=True,
        timeout=60,
    )
    assert ("RuntimeWarning" in done.stderr and "DeprecationWarning" in done.stderr) is shown, done.stderr
    assert shown or done.stderr == ""


def test_the_largest_seed_runs() -> None:
    assert main([str(PUT_ON), "--scene", "--seed", str(options.SEED_RANGE[1])]) == 0


def test_the_retry_range_is_the_action_files() -> None:
    bounds = {type(m).__name__: m for m in Action.model_fields["retry"].metadata}
    assert (bounds["Ge"].ge, bounds["Le"].le) == options.RETRY_RANGE


def test_the_readme_states_the_exit_codes_and_ranges_as_they_are() -> None:
    text = (ROOT / "README.md").read_text()
    section = text[text.index("Exit codes, the same for every command") : text.index("## Failure injection")]
    codes = [int(c) for c in re.findall(r"^\| (\d+) \|", section, flags=re.MULTILINE)]
    assert codes == [0, 1, 2, 130, 143]
    assert f"`{INTERRUPTED}`" in section
    for option, (low, high) in (
        ("--seed", options.SEED_RANGE),
        ("--retry", options.RETRY_RANGE),
        ("--jobs", options.JOBS_RANGE),
    ):
        assert f"`{option}` {low} to {high}" in section, option
    run_only = re.search(r"only means something in a run \(([^)]*)\)", " ".join(section.split()))
    assert run_only is not None
    assert re.findall(r"`--([a-z]+)`", run_only[1]) == list(RUN_OPTIONS)


def misuse_table(work: Path) -> str:
    """The table for the issue's note: each misuse, its exit code and its stderr, run now."""
    rows = ["| command | exit | stderr |", "|---|---|---|"]
    for misuse in MISUSES:
        code, err = run(misuse, work)
        first = err.strip().splitlines()[0] if err.strip() else "(nothing)"
        first = first.replace(str(work), "work").replace("|", "\\|")
        shown = misuse.shown().replace("|", "\\|")
        rows.append(f"| `{shown[:90]}` | {code} | {first[:150]} |")
    return "\n".join(rows)


if __name__ == "__main__":
    import contextlib
    import tempfile

    with tempfile.TemporaryDirectory() as folder, open(os.devnull, "w") as quiet:
        with contextlib.redirect_stdout(quiet):
            work = make_work(Path(folder))
        print(misuse_table(work))
