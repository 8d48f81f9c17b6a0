"""``secrun inject`` and ``--inject`` end to end: listing, planning, running a suite, traces, exit codes."""

from __future__ import annotations

import json
import shlex
from pathlib import Path

import pytest

from secrun.cli import main
from secrun.paths import ACTIONS, ROOT
from secrun.report.trace import read_trace
from secrun.sim.faults import FAULTS

PUT_ON = ACTIONS / "put_on.yaml"
POKE = ACTIONS / "poke.yaml"


def test_list_names_every_fault_and_its_parameters(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["inject", "--list"]) == 0
    out = capsys.readouterr().out
    for name in FAULTS:
        assert f"\n{name}  (" in out, name
    assert "role=obj2" in out and "lasts" in out and "row=(required)" in out


def test_list_as_json(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["inject", "--list", "--json"]) == 0
    catalogue = json.loads(capsys.readouterr().out)
    assert sorted(entry["name"] for entry in catalogue) == sorted(FAULTS)


def test_the_plan_lists_the_generated_cases(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["inject", str(POKE), "--json"]) == 0
    cases = json.loads(capsys.readouterr().out)
    kinds = {c["fault_kind"] for c in cases}
    assert {"knock", "remove", "stall", "stuck", "flicker", "delay"} <= kinds
    assert all(c["reason"] for c in cases if c["status"] != "detectable")


def test_all_runs_the_suite_and_reports_coverage(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["inject", str(POKE), "--all", "--json"]) == 0
    (report,) = json.loads(capsys.readouterr().out)
    summary = report["summary"]
    assert summary["cases"] >= 10 and summary["correct"] == summary["cases"]
    assert summary["wrong"] == summary["missed"] == summary["alarms"] == 0
    assert summary["latency_max"] >= summary["latency_median"] > 0
    detected = [c for c in report["cases"] if c["verdict"] == "correct"]
    assert all(c["latency"] is not None and c["latency"] >= 0 for c in detected)


def test_the_coverage_table_is_printed(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["inject", str(POKE), "--all"]) == 0
    out = capsys.readouterr().out
    for column in ("cases", "detected", "correct", "wrong", "missed", "latency med", "recovered"):
        assert column in out
    assert "poke" in out


@pytest.mark.parametrize(
    ("argv", "message"),
    [
        (["inject"], "give ACTION files or folders"),
        (["inject", "missing.yaml"], "missing.yaml: no such file or directory"),
        (["inject", str(POKE), "--jobs", "0"], "give a whole number of processes"),
        (
            ["inject", str(POKE), str(PUT_ON), "--scene", str(ACTIONS / "scenes" / "poke.yaml")],
            "--scene takes one",
        ),
    ],
)
def test_bad_usage_exits_2_with_one_line(
    argv: list[str], message: str, capsys: pytest.CaptureFixture[str]
) -> None:
    assert main(argv) == 2
    err = capsys.readouterr().err
    assert message in err and len(err.strip().splitlines()) == 1, err


def test_an_injected_fault_is_in_the_live_view_and_the_trace(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    trace = tmp_path / "knocked.jsonl"
    assert (
        main([str(PUT_ON), "--scene", "--inject", "knock@S3:role=obj2,after=1", "--trace", str(trace)]) == 1
    )
    out = capsys.readouterr().out
    assert "fault knock@S3:role=obj2,after=1: bucket (obj2)" in out
    assert "constant_violation" in out and "R6 r(obj2,place) became N" in out
    records = list(read_trace(trace))
    onset = next(r for r in records if r["event"] == "fault" and r["phase"] == "onset")
    assert onset["name"] == "knock" and onset["params"]["role"] == "obj2" and onset["state"] == "S3"
    failure = next(r for r in records if r["event"] == "failure")
    assert failure["time"] > onset["onset"] > 0
    summary = records[-1]
    assert summary["event"] == "summary" and summary["faults"][0]["fault"] == "knock@S3:role=obj2,after=1"
    assert summary["faults"][0]["onset"] == onset["onset"]


def test_a_precondition_broken_at_run_time_exits_1(capsys: pytest.CaptureFixture[str]) -> None:
    """The scene serves the action (it is checked before the run); the fault breaks S1 as the run starts."""
    assert main([str(PUT_ON), "--scene", "--inject", "remove:role=obj2"]) == 1
    out = capsys.readouterr().out
    assert "failed (precondition)" in out and "R6 r(obj2,place) is A (vision), expected T" in out


@pytest.mark.parametrize(
    ("fault", "message"),
    [
        ("kick@S3", "no fault named 'kick'"),
        ("knock@S9", "put_on has no state S9"),
        ("knock:role=obj3", "'obj3' is not one of"),
    ],
)
def test_a_bad_injected_fault_exits_2_before_any_physics(
    fault: str, message: str, capsys: pytest.CaptureFixture[str]
) -> None:
    assert main([str(PUT_ON), "--scene", "--inject", fault]) == 2
    err = capsys.readouterr().err
    assert message in err and err.startswith("secrun: fault ") and len(err.strip().splitlines()) == 1


def test_inject_needs_a_run(capsys: pytest.CaptureFixture[str]) -> None:
    assert main([str(PUT_ON), "--inject", "knock@S3"]) == 2
    assert "--inject applies only to a run: add --scene" in capsys.readouterr().err


@pytest.mark.parametrize(
    ("fault", "line"),
    [
        (
            "knock:role=place",
            "secrun: fault 'knock:role=place' cannot be made in this scene: the table (place) is fixed in "
            "the scene: it cannot be knocked",
        ),
        (
            "slip@S1:after=0.3",
            "secrun: fault 'slip@S1:after=0.3' cannot be made at its onset in S1 (0.30 s): the hand holds "
            "nothing at onset: there is no grip to give way",
        ),
        (
            "knock@S3:when=R5:T",
            "secrun: fault 'knock@S3:when=R5:T' was never made, in a run that succeeded: R5 r(obj1,place) "
            "never became T once S3 was entered",
        ),
    ],
)
def test_a_fault_that_cannot_be_made_exits_2_with_one_line_saying_why(
    fault: str, line: str, capsys: pytest.CaptureFixture[str]
) -> None:
    assert main([str(PUT_ON), "--scene", "--inject", fault]) == 2
    captured = capsys.readouterr()
    assert captured.err.splitlines() == [line]
    assert "result" not in captured.out, "no summary of a run that tested nothing"


def test_a_fault_the_scene_cannot_make_begins_no_trace(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    trace = tmp_path / "never.jsonl"
    assert main([str(PUT_ON), "--scene", "--inject", "remove:role=tool", "--trace", str(trace)]) == 2
    assert "the hand (tool) is the robot's own hand" in capsys.readouterr().err
    assert not trace.exists(), "refused before the run"


def test_the_readme_shows_what_a_fault_not_made_prints(capsys: pytest.CaptureFixture[str]) -> None:
    text = (ROOT / "README.md").read_text()
    section = text[text.index("A fault that cannot be made is bad input") :]
    start = section.index("```text\n") + len("```text\n")
    block = section[start : section.index("\n```", start)]
    command, shown = block.splitlines()
    argv = shlex.split(command.removeprefix("$ "))
    assert argv[0] == "secrun"
    assert main(argv[1:]) == 2
    assert capsys.readouterr().err.splitlines() == [shown]


def test_the_suite_runs_on_a_dask_cluster_as_on_local_processes(capsys: pytest.CaptureFixture[str]) -> None:
    # Its cases are episodes: the same engines as a batch's run them, to the same verdicts.
    pytest.importorskip("distributed")
    verdicts = {}
    for engine in ("local", "dask"):
        assert main(["inject", str(POKE), "--all", "--json", "--jobs", "2", "--engine", engine]) == 0
        (report,) = json.loads(capsys.readouterr().out)
        verdicts[engine] = [(c["fault"], c["verdict"], c["observed"]) for c in report["cases"]]
    local, dask = verdicts["local"], verdicts["dask"]
    assert [v[:2] for v in local] == [v[:2] for v in dask]
    strip = [{k: v for k, v in (o or {}).items() if k != "wall"} for _, _, o in local]
    assert strip == [{k: v for k, v in (o or {}).items() if k != "wall"} for _, _, o in dask]
