"""``secrun ACTION.yaml --scene``: live transitions, the summary, traces, seeds and exit codes, end to end."""

from __future__ import annotations

from pathlib import Path

import pytest

from secrun.cli import main
from secrun.paths import ACTIONS
from secrun.report.trace import read_trace
from tests.support.files import copy_put_on

PUT_ON = ACTIONS / "put_on.yaml"


def test_put_on_runs_live_and_writes_a_trace(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    trace = tmp_path / "put_on.jsonl"
    assert main([str(PUT_ON), "--scene", "--trace", str(trace)]) == 0
    out = capsys.readouterr().out
    # Each transition, live, names the relation that changed with its sensor; then the summary.
    assert "S1 → S2  R1 r(tool,obj1) N→T (tactile)" in out
    assert "S3 → S4  R4 r(obj1,obj2) N→T (vision)" in out
    for field in ("result", "success", "sim time", "wall time", "real-time factor"):
        assert field in out
    records = list(read_trace(trace))
    kinds = [r["event"] for r in records]
    assert kinds[:2] == ["header", "start"] and kinds[-2] == "end" and kinds[-1] == "summary"
    assert kinds.count("transition") == 4
    assert records[-1]["success"] is True and records[-1]["visited"] == ["S1", "S2", "S3", "S4", "S5"]
    events = [r for r in records[1:-1] if r["event"] != "snapshot"]
    for record in events:
        assert len(record["relations"]) == 6 and len(record["tool"]) == 7
    transitions = [r for r in records if r["event"] == "transition"]
    assert [r["relations"] for r in transitions][-1] == "NNNTNT"
    times = [r["t"] for r in records[1:-1]]
    assert times == sorted(times)


def test_same_seed_gives_an_identical_trace(tmp_path: Path) -> None:
    a, b, c = tmp_path / "a.jsonl", tmp_path / "b.jsonl", tmp_path / "c.jsonl"
    for path, seed in ((a, "7"), (b, "7"), (c, "8")):
        assert main([str(PUT_ON), "--scene", "--seed", seed, "--trace", str(path)]) == 0
    assert a.read_bytes() == b.read_bytes()
    assert a.read_bytes() != c.read_bytes()


def test_a_trace_cut_off_mid_line_is_valid_up_to_its_last_whole_line(tmp_path: Path) -> None:
    trace = tmp_path / "t.jsonl"
    assert main([str(PUT_ON), "--scene", "--trace", str(trace)]) == 0
    text = trace.read_text()
    cut = tmp_path / "cut.jsonl"
    cut.write_text(text[: len(text) // 2])
    whole = text[: len(text) // 2].count("\n")
    assert len(list(read_trace(cut))) == whole


def test_a_failed_action_exits_1_with_its_sentence(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    action = copy_put_on(tmp_path, ("mass: 0.15", "mass: 12.0"))
    assert main([str(action), "--scene"]) == 1
    out = " ".join(capsys.readouterr().out.split())
    assert "failed (unexpected_change)" in out
    assert "In S2, while move(lifted) ran, R1 r(tool,obj1) became N (tactile) but the chain expects T" in out


def test_a_scene_whose_first_column_does_not_hold_exits_2_located(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    action = copy_put_on(tmp_path, ("pose: {pos: [0.52, -0.12]}", "pose: {pos: [0.0, 0.0], rests_on: obj2}"))
    assert main([str(action), "--scene"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1
    assert ":8:5: precondition:" in err[0] and "R4 r(obj1,obj2) reads T, S1 expects N" in err[0]


def test_a_scene_out_of_reach_exits_2_located(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    action = copy_put_on(tmp_path, ("pose: {pos: [0.52, -0.12]}", "pose: {pos: [1.30, -0.12]}"))
    assert main([str(action), "--scene"]) == 2
    err = capsys.readouterr().err
    assert "put_on.yaml:11:" in err and "out-of-reach" in err and "Traceback" not in err


def test_options_not_built_yet_exit_2_with_one_line(capsys: pytest.CaptureFixture[str]) -> None:
    assert main([str(PUT_ON), "--scene", "--viewer"]) == 2
    assert capsys.readouterr().err.count("\n") == 1


def test_an_unwritable_trace_exits_2_with_one_line(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    assert main([str(PUT_ON), "--scene", "--trace", str(tmp_path)]) == 2  # a folder, not a file
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and f"cannot write the trace {tmp_path}" in err


def test_no_arguments_is_usage_on_stderr_and_exit_2(capsys: pytest.CaptureFixture[str]) -> None:
    assert main([]) == 2
    captured = capsys.readouterr()
    assert captured.out == "" and "usage: secrun ACTION.yaml" in captured.err


def test_a_fault_the_onset_cannot_make_stops_the_run_its_trace_ending_with_why(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    """The held cup has just left the table: no obstacle fits between it and the table."""
    trace = tmp_path / "blocked.jsonl"
    fault = "block@S3:role=place,how=obstacle"
    assert main([str(PUT_ON), "--scene", "--inject", fault, "--trace", str(trace)]) == 2
    captured = capsys.readouterr()
    (line,) = captured.err.splitlines()
    assert line.startswith(f"secrun: fault {fault!r} cannot be made at its onset in S3 (2.96 s): ")
    assert line.endswith("no room for an obstacle between them")
    assert f"S3  fault not made {fault}" in captured.out
    records = list(read_trace(trace))
    last = records[-1]
    assert (last["event"], last["phase"], last["state"]) == ("fault", "not_made", "S3")
    assert line.endswith(last["reason"]) and trace.read_text().endswith("}\n"), "whole lines, the reason last"
    assert not any(r["event"] in ("failure", "end", "summary") for r in records), "the run stopped there"
