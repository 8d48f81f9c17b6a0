"""Traces of format 2 (docs/trace.md): the header, snapshots of the whole scene at every change and at the
stated rate, the JSON Schema every line meets, old traces refused, and the observed chain read back.

Real MuJoCo runs: put_on, cut (a held knife: the hand is an object beside the roles) and stir (content in a
bowl) in the fast set; every shipped action under ``-m slow``.
"""

from __future__ import annotations

import json
import math
from pathlib import Path

import jsonschema
import pytest

from secrun.cli import main
from secrun.exceptions import TraceFormatError
from secrun.paths import ACTIONS, SCHEMAS, default_scene_path
from secrun.report.trace import read_trace
from secrun.report.trace_records import read_records
from secrun.sec import Pair, Sec, load_sec, observed_chain, read_header, read_samples, trace_bindings
from secrun.sec.trace import SNAPSHOT_RATE
from secrun.spec.scene import load_scene_file
from secrun.testing import run_action
from tests.support.traces import ShippedTrace

FAST = ("put_on", "cut", "stir")
ALL = sorted(p.stem for p in ACTIONS.glob("*.yaml"))
#: Actions whose observed chain has one column more than the file's: the cover hides the block from the
#: camera while it is lowered, a moment before it touches the table (the file has both change at once).
SEEN_IN_TWO_STEPS = {"hide", "uncover"}
VALIDATOR = jsonschema.Draft202012Validator(json.loads((SCHEMAS / "trace.schema.json").read_text()))


@pytest.fixture(scope="module")
def traces(shipped_trace: ShippedTrace) -> dict[str, Path]:
    return {name: shipped_trace(name) for name in FAST}


def _snapshots(trace: Path) -> list[dict]:
    return [r for r in read_trace(trace) if r["event"] == "snapshot"]


@pytest.mark.parametrize("name", FAST)
def test_the_header_names_the_run_its_bindings_and_every_object(name: str, traces: dict[str, Path]) -> None:
    header = read_header(traces[name])
    scene = load_scene_file(default_scene_path(ACTIONS / f"{name}.yaml"))
    bound = {role.value: spec.name for role, spec in scene.objects.bound().items()}
    assert header["format"] == "secrun-trace" and header["version"] == 2
    assert header["action"] == name and header["seed"] is None and header["snapshot_rate"] == SNAPSHOT_RATE
    assert header["scene"] == str(default_scene_path(ACTIONS / f"{name}.yaml"))
    assert trace_bindings(traces[name]) == bound
    assert set(header["bindings"]) == {"tool", "obj1", "obj2", "place"}
    # Every object, the hand and the table included, even where the tool is a held knife or spoon.
    assert set(header["objects"]) == set(bound.values()) | {"hand"}
    assert "table" in header["objects"]


@pytest.mark.parametrize("name", FAST)
def test_snapshots_come_at_every_change_and_in_every_slot_of_the_stated_rate(
    name: str, traces: dict[str, Path]
) -> None:
    records = list(read_trace(traces[name]))
    header, snapshots = records[0], _snapshots(traces[name])
    objects = header["objects"]
    end = next(r for r in records if r["event"] == "end")
    times = [s["t"] for s in snapshots]
    assert times == sorted(times) and times[0] == 0.0 and times[-1] == end["t"]
    # At least one snapshot in every 1/20 s of sim time.
    slots = {math.floor(t * SNAPSHOT_RATE + 1e-9) for t in times}
    assert slots >= set(range(math.floor(end["t"] * SNAPSHOT_RATE)))
    for snap in snapshots:
        assert list(snap["poses"]) == objects
        assert all(sorted(pair) == pair and set(pair) <= set(objects) for pair in snap["touching"])
        assert snap["touching"] == sorted(snap["touching"]) and set(snap["absent"]) <= set(objects)
    # Between two snapshots of one slot, only a change of some pair's relation makes the second (the
    # last one shows the scene as the run ends, whatever changed).
    for before, after in zip(snapshots, snapshots[1:-1], strict=False):
        if math.floor(before["t"] * SNAPSHOT_RATE + 1e-9) == math.floor(after["t"] * SNAPSHOT_RATE + 1e-9):
            assert (before["touching"], before["absent"]) != (after["touching"], after["absent"])


@pytest.mark.parametrize("name", FAST)
def test_every_line_meets_the_schema(name: str, traces: dict[str, Path]) -> None:
    for number, line in enumerate(traces[name].read_text().splitlines(), start=1):
        errors = [e.message for e in VALIDATOR.iter_errors(json.loads(line))]
        assert not errors, f"{traces[name]}:{number}: {errors[0]}"


def test_a_failed_run_with_a_fault_meets_the_schema_and_shows_what_happened(tmp_path: Path) -> None:
    trace = tmp_path / "knocked.jsonl"
    run = run_action(ACTIONS / "put_on.yaml", inject=["knock@S3:role=obj2,after=1"], trace=trace)
    assert not run.outcome.success
    records = list(read_trace(trace))
    assert {"fault", "failure", "end", "summary"} <= {r["event"] for r in records}
    assert all(VALIDATOR.is_valid(r) for r in records)
    # The knock lifts the bucket off the table: the scene's own bucket-table row shows it.
    assert "N" in observed_chain(trace).sec.row("bucket-table")


def test_the_schema_is_a_2020_12_schema_and_refuses_what_is_no_trace_line() -> None:
    jsonschema.Draft202012Validator.check_schema(VALIDATOR.schema)
    header = {"event": "header", "format": "secrun-trace", "version": 1}
    assert not VALIDATOR.is_valid(header)
    assert not VALIDATOR.is_valid({"event": "snapshot", "t": 0.0})
    assert not VALIDATOR.is_valid({"event": "telemetry"})


def test_the_wrench_is_what_the_world_pushes_on_the_hand(traces: dict[str, Path]) -> None:
    snapshots = _snapshots(traces["put_on"])
    carried = sorted(s["wrench"][2] for s in snapshots if s["state"] == "S3")
    # Carrying the 0.15 kg cup the hand feels its weight, down; at rest at the end, nothing.
    assert carried[len(carried) // 2] == pytest.approx(-0.15 * 9.81, abs=0.25)
    assert all(abs(f) < 0.5 for f in snapshots[-1]["wrench"])


def test_a_held_tools_hand_is_judged_by_its_contact_sensors_as_a_tasks_unbound_pair(
    traces: dict[str, Path],
) -> None:
    # The hand plays no role in cut: its pairs come from the sensors the scene has for it, through/near as
    # a task's unbound pairs (one reader for both). It grips the knife from the first snapshot to the last.
    snapshots = _snapshots(traces["cut"])
    knife = read_header(traces["cut"])["bindings"]["tool"]
    assert all(sorted(["hand", knife]) in s["touching"] for s in snapshots)
    assert all("hand" not in s["absent"] for s in snapshots)


def test_the_observed_chain_over_object_pairs(traces: dict[str, Path]) -> None:
    observed = observed_chain(traces["put_on"])
    assert observed.sec == Sec.of({"cup-hand": "NTTTN", "bucket-cup": "NNNTT", "cup-table": "TTNNN"})
    assert observed.sec.name == "put_on" and len(observed.times) == 5
    assert observed.times == tuple(sorted(observed.times)) and observed.times[0] == 0.0


@pytest.mark.parametrize("name", FAST)
def test_the_observed_role_chain_of_a_run_is_its_actions_core(name: str, traces: dict[str, Path]) -> None:
    _assert_core(name, traces[name])


@pytest.mark.slow
@pytest.mark.parametrize("name", ALL)
def test_every_action_is_observed_as_its_chain(name: str, shipped_trace: ShippedTrace) -> None:
    trace = shipped_trace(name, 1)
    assert all(VALIDATOR.is_valid(r) for r in read_trace(trace))
    _assert_core(name, trace)


def _assert_core(name: str, trace: Path) -> None:
    """Labels matter (put_on and take_down have permuted rows), so the chains are compared with ``==``; the
    action's dont_care rows are marked in the observed chain (from the trace's start record), so ``core()``
    drops them on both sides, and rows that never change in the file are gone from both too."""
    action = load_sec(ACTIONS / f"{name}.yaml").core()
    observed = observed_chain(trace, roles=True)
    assert set(observed.sec.pairs) <= {Pair.parse(p) for p in load_sec(ACTIONS / f"{name}.yaml").pairs}
    core = observed.sec.core()
    if name in SEEN_IN_TWO_STEPS:
        # The same rows, and every column of the file, in order, among the observed ones.
        assert set(core.pairs) == set(action.pairs), f"{action}\n{core}"
        expected = ["".join(action.row(p)[j] for p in core.pairs) for j in range(action.n_columns)]
        seen = iter(core.columns)
        assert all(column in seen for column in expected), f"{action}\n{core}"
    else:
        assert core == action, f"{action}\n{core}"


# -- old traces and the readers --------------------------------------------------------------------------


@pytest.fixture
def old_trace(traces: dict[str, Path], tmp_path: Path) -> Path:
    """put_on's trace as secrun wrote them before format 2: no header, the start record first."""
    lines = traces["put_on"].read_text().splitlines(keepends=True)
    path = tmp_path / "old.jsonl"
    path.write_text("".join(line for line in lines[1:] if '"snapshot"' not in line))
    return path


def test_secrun_plot_refuses_an_old_trace_with_one_line(
    old_trace: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    out = tmp_path / "old.png"
    capsys.readouterr()
    assert main(["plot", str(old_trace), "-o", str(out)]) == 2
    err = capsys.readouterr().err
    assert err.startswith(f"secrun: {old_trace}:1:1: old-trace: ") and err.count("\n") == 1, err
    assert "run the action again with --trace" in err and not out.exists()


@pytest.mark.parametrize(
    "reader",
    [
        lambda p: list(read_trace(p)),
        read_records,
        read_samples,
        observed_chain,
        trace_bindings,
    ],
    ids=["read_trace", "read_records", "read_samples", "observed_chain", "trace_bindings"],
)
def test_every_reader_refuses_an_old_trace(reader, old_trace: Path) -> None:  # noqa: ANN001
    with pytest.raises(TraceFormatError, match=r"old\.jsonl:1:1: old-trace: its first line is not a "):
        reader(old_trace)


def test_another_version_is_refused(traces: dict[str, Path], tmp_path: Path) -> None:
    lines = traces["put_on"].read_text().splitlines(keepends=True)
    header = json.loads(lines[0])
    header["version"] = 3
    path = tmp_path / "v3.jsonl"
    path.write_text(json.dumps(header) + "\n" + "".join(lines[1:]))
    with pytest.raises(TraceFormatError, match="old-trace: its header says format 'secrun-trace', version 3"):
        observed_chain(path)


# -- samples from snapshots, without physics -------------------------------------------------------------


def _snapshot(t: float, touching: list[list[str]], absent: list[str] = ()) -> dict:  # type: ignore[assignment]
    pose = [0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0]
    return {
        "event": "snapshot",
        "t": t,
        "state": "S1",
        "poses": dict.fromkeys(("hand", "cup", "table"), pose),
        "tool": pose,
        "wrench": [0.0] * 6,
        "touching": touching,
        "absent": list(absent),
    }


def _written(tmp_path: Path, *snapshots: dict) -> Path:
    header = {
        "event": "header",
        "format": "secrun-trace",
        "version": 2,
        "action": "lift",
        "scene": None,
        "seed": None,
        "bindings": {"tool": "hand", "obj1": "cup", "obj2": None, "place": "table"},
        "objects": ["hand", "cup", "table"],
        "snapshot_rate": 20,
    }
    path = tmp_path / "lift.jsonl"
    lines = [header, *snapshots]
    assert all(VALIDATOR.is_valid(line) for line in lines)
    path.write_text("".join(json.dumps(line) + "\n" for line in lines))
    return path


def test_a_pair_is_absent_touching_or_not_and_a_flicker_never_shows(tmp_path: Path) -> None:
    trace = _written(
        tmp_path,
        _snapshot(0.0, [["cup", "table"]]),
        _snapshot(0.05, [["cup", "table"]]),
        _snapshot(0.06, [["cup", "hand"], ["cup", "table"]]),  # one snapshot only: a flicker
        _snapshot(0.08, [["cup", "table"]]),
        _snapshot(0.10, [["cup", "hand"], ["cup", "table"]]),
        _snapshot(0.15, [["cup", "hand"]]),
        _snapshot(0.20, [["cup", "hand"]]),
        _snapshot(0.25, [], ["cup"]),
        _snapshot(0.30, [], ["cup"]),
    )
    samples = read_samples(trace)
    hand_cup, hand_table, cup_table = Pair("hand", "cup"), Pair("hand", "table"), Pair("cup", "table")
    assert samples[0] == (0.0, {hand_cup: "N", hand_table: "N", cup_table: "T"})
    assert samples[-1][1] == {hand_cup: "A", hand_table: "N", cup_table: "A"}
    chain = observed_chain(trace).sec
    assert chain == Sec.of({"cup-hand": "NTTA", "cup-table": "TTNA"})
    assert observed_chain(trace, debounce=1).sec.n_columns == 6
    assert observed_chain(trace, roles=True).sec == Sec.of({"tool-obj1": "NTTA", "obj1-place": "TTNA"})
    assert observed_chain(trace, roles=True).times == (0.0, 0.10, 0.15, 0.25)
    kept = observed_chain(trace, roles=True, drop_static=False).sec
    assert kept == Sec.of({"tool-obj1": "NTTA", "tool-place": "NNNN", "obj1-place": "TTNA"})
