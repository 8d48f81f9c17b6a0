"""`secrun task`: a report per step, one trace, exit 0 / 1 / 2; a step's failure names the step, its action,
the state and the relation, and the later steps do not run."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from secrun.cli import main
from secrun.paths import ACTIONS
from tests.support.data import INVALID_TASKS, ONTO_THE_BUCKET


def test_a_shipped_task_by_name_runs_with_a_report_per_step_and_one_trace(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    trace = tmp_path / "task.jsonl"
    assert main(["task", "cup_round_trip", "--seed", "2", "--trace", str(trace)]) == 0
    out = capsys.readouterr().out
    for heading in ("step 1/3: put_on", "step 2/3: take_down", "step 3/3: pick_place (tool=hand, obj1=cup"):
        assert heading in out
    assert out.count("result    success") == 3
    assert "3 of 3 succeeded: put_on → take_down → pick_place" in out and "seed 2" in out
    records = [json.loads(line) for line in trace.read_text().splitlines()]
    assert records[0]["event"] == "header" and records[0]["seed"] == 2
    assert sum(r["event"] == "step" for r in records) == 3 and records[-1]["event"] == "summary"


def test_a_failing_step_is_named_exit_1_and_ends_the_task(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["task", str(ONTO_THE_BUCKET)]) == 1
    captured = capsys.readouterr()
    assert "step 2/2" not in captured.out  # put_on never ran
    assert "failed at step 1 (pick_place, postcondition)" in captured.out
    (line,) = captured.err.splitlines()
    assert line.startswith("secrun: onto_the_bucket failed at step 1 (pick_place) (postcondition): In S3, ")
    assert "R5 r(obj1,place) is N (vision), expected T" in line


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (
            ["task", str(INVALID_TASKS / "error_chain_mismatch.yaml")],
            "error_chain_mismatch.yaml:11:5: chain-mismatch",
        ),
        (["task", "nope"], "secrun task: error: nope: no such task file (nor a shipped task: cup_round_trip"),
        (["task", str(ACTIONS / "put_on.yaml")], "not-a-task: "),
        (
            ["task", "cup_round_trip", "--trace", "/no/such/folder/t.jsonl"],
            "the folder /no/such/folder does not exist",
        ),
        (["task", "cup_round_trip", "--seed", "-1"], "--seed"),
    ],
)
def test_bad_input_is_one_line_exit_2(
    args: list[str], message: str, capsys: pytest.CaptureFixture[str]
) -> None:
    assert main(args) == 2
    captured = capsys.readouterr()
    assert captured.out == ""
    lines = captured.err.splitlines()
    assert len(lines) == 1 and message in lines[0], captured.err
    assert "Traceback" not in captured.err


def test_the_usage_lists_secrun_task(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["--help"]) == 0
    assert "secrun task TASK.yaml [--seed N] [--inject F]" in capsys.readouterr().out


def test_a_fault_names_its_step_and_is_diagnosed_there(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    # The cup slips out of the hand just as take_down (step 2) carries it off the bucket: step 2 fails in
    # the state the fault was injected into (the cup falls back onto the bucket, R4, or leaves the pads,
    # R1: whichever the sensors see first), and pick_place never runs.
    trace = tmp_path / "task.jsonl"
    args = ["task", "cup_round_trip", "--inject", "take_down/slip@S3:after=0.2", "--retry", "0"]
    assert main([*args, "--trace", str(trace)]) == 1
    captured = capsys.readouterr()
    assert "step 3/3" not in captured.out
    (line,) = captured.err.splitlines()
    assert line.startswith("secrun: cup_round_trip failed at step 2 (take_down) (unexpected_change): In S3")
    assert "R4 r(obj1,obj2) became T" in line or "R1 r(tool,obj1)" in line
    summary = json.loads(trace.read_text().splitlines()[-1])
    (fault,) = summary["faults"]
    assert fault["step"] == 1 and fault["fault"] == "slip@S3:after=0.2" and fault["onset"] > 0
    assert [s["success"] for s in summary["steps"]] == [True, False]


@pytest.mark.parametrize(
    ("fault", "message"),
    [
        ("slip@S3", "a task's fault names its step, STEP/FAULT, e.g. 2/slip@S3 or put_on/slip@S3"),
        ("4/slip@S3", "the task has steps 1 to 3, not 4"),
        ("push/slip@S3", "no step runs 'push'; name the step by its number (1 put_on, 2 take_down"),
        ("2/slip@S9", "S9"),
        ("1/wobble@S2", "wobble"),
    ],
)
def test_a_fault_that_names_no_step_of_the_task_is_one_line_exit_2(
    fault: str, message: str, capsys: pytest.CaptureFixture[str]
) -> None:
    assert main(["task", "cup_round_trip", "--inject", fault]) == 2
    captured = capsys.readouterr()
    assert captured.out == "", "nothing was built"
    (line,) = captured.err.splitlines()
    assert message in line


def test_run_options_a_task_refuses_before_it_runs(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["task", "cup_round_trip", "--fps", "10"]) == 2
    assert "--fps applies only to a recording: add --record OUT.mp4|gif" in capsys.readouterr().err
    assert main(["task", "cup_round_trip", "--record", "task.avi"]) == 2
    assert "the video must end in .mp4 or .gif" in capsys.readouterr().err
