"""The one trace of a task: the format of a single action's trace, each step opened by a `step` line, times
running on from step to step, and snapshots over every pair of the task's objects (hand and table
included): the ground truth of the task's whole chain. Every line meets schemas/trace.schema.json.
"""

from __future__ import annotations

import json
from pathlib import Path

import jsonschema
import pytest

from secrun.paths import SCHEMAS, TASKS
from secrun.report.trace import TraceWriter, task_summary
from secrun.runs.task import TaskResult, run_task
from secrun.sec import observed_chain, read_samples, trace_bindings
from secrun.sec.pair import Pair
from secrun.sim.task_scene import TaskWorld
from secrun.spec.task import load_task_file
from tests.support.data import ONTO_THE_BUCKET

VALIDATOR = jsonschema.Draft202012Validator(json.loads((SCHEMAS / "trace.schema.json").read_text()))
TASK = TASKS / "cup_round_trip.yaml"


def traced(path: Path, task: Path = TASK, seed: int | None = None) -> TaskResult:
    writers: list[TraceWriter] = []

    def ready(world: TaskWorld):  # type: ignore[no-untyped-def]
        writers.append(TraceWriter(path, world, scene=task, seed=seed))
        return writers[0].step_hooks

    result = run_task(load_task_file(task), seed=seed, on_ready=ready)
    writers[0].summary(task_summary(result, task, seed))
    writers[0].close()
    return result


@pytest.fixture(scope="module")
def trace(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, TaskResult]:
    path = tmp_path_factory.mktemp("task") / "task.jsonl"
    return path, traced(path)


def _records(path: Path) -> list[dict]:
    return [json.loads(line) for line in path.read_text().splitlines()]


def test_every_line_meets_the_schema(trace: tuple[Path, TaskResult]) -> None:
    path, result = trace
    assert result.success
    for number, record in enumerate(_records(path), start=1):
        errors = sorted(VALIDATOR.iter_errors(record), key=str)
        assert not errors, f"line {number} ({record['event']}): {errors[0].message}"


def test_the_header_lists_every_task_object_and_the_steps(trace: tuple[Path, TaskResult]) -> None:
    path, _ = trace
    header = _records(path)[0]
    assert header["objects"] == ["hand", "table", "cup", "bucket"]
    assert header["bindings"] == dict.fromkeys(("tool", "obj1", "obj2", "place"))
    assert [s["action"] for s in header["task"]["steps"]] == ["put_on", "take_down", "pick_place"]
    assert trace_bindings(path) == {}  # a task binds the roles per step, not once


def test_each_step_opens_with_its_line_and_its_lines_carry_its_index(trace: tuple[Path, TaskResult]) -> None:
    path, result = trace
    records = _records(path)
    steps = [r for r in records if r["event"] == "step"]
    assert [(s["index"], s["action"]) for s in steps] == [(0, "put_on"), (1, "take_down"), (2, "pick_place")]
    assert steps[2]["bindings"] == {"tool": "hand", "obj1": "cup", "place": "table"}
    assert [s["t"] for s in steps] == pytest.approx([start for start, _ in result.boundaries], abs=1e-6)
    times = [r["t"] for r in records if "t" in r]
    assert times == sorted(times)  # the task's one clock, on from step to step
    current = -1
    for record in records[1:-1]:
        if record["event"] == "step":
            current = record["index"]
        else:
            assert record["step"] == current, record
    ends = [r for r in records if r["event"] == "end"]
    assert len(ends) == 3 and all(e["success"] for e in ends)
    summary = records[-1]
    assert summary["event"] == "summary" and summary["success"]
    bounds = [t for step in summary["steps"] for t in (step["start"], step["end"])]
    assert bounds == pytest.approx([t for pair in result.boundaries for t in pair], abs=1e-6)


def test_snapshots_cover_every_pair_and_show_the_whole_chain(trace: tuple[Path, TaskResult]) -> None:
    path, _ = trace
    samples = read_samples(path)
    assert len(samples[0][1]) == 6  # every pair of hand, table, cup, bucket
    chain = observed_chain(path).sec
    rows = {str(p): "".join(row) for p, row in zip(chain.pairs, chain.rows, strict=True)}
    # The cup goes up onto the bucket, down beside it, and across the table: three grasps and releases.
    assert rows["cup-hand"].replace("NN", "N").count("NT") == 3
    assert "T" in rows[str(Pair("bucket", "cup"))]
    assert rows["cup-table"][0] == "T" and rows["cup-table"][-1] == "T" and "N" in rows["cup-table"]


def test_the_same_seed_writes_the_same_trace(tmp_path: Path) -> None:
    first, second = tmp_path / "a.jsonl", tmp_path / "b.jsonl"
    traced(first, seed=4)
    traced(second, seed=4)
    assert first.read_bytes() == second.read_bytes()


def test_a_failed_tasks_trace_meets_the_schema_and_ends_with_the_failed_step(tmp_path: Path) -> None:
    path = tmp_path / "task.jsonl"
    result = traced(path, ONTO_THE_BUCKET)
    assert not result.success
    records = _records(path)
    assert all(not list(VALIDATOR.iter_errors(r)) for r in records)
    assert [r["index"] for r in records if r["event"] == "step"] == [0]  # put_on never began
    failure = next(r for r in records if r["event"] == "failure")
    assert failure["step"] == 0 and failure["kind"] == "postcondition" and failure["state"] == "S3"
    summary = records[-1]
    assert summary["success"] is False and summary["failure"]["kind"] == "postcondition"
    assert [s["action"] for s in summary["steps"]] == ["pick_place"]


def test_a_held_tool_tasks_trace_keeps_the_hand_on_the_knife_and_shows_each_stroke(tmp_path: Path) -> None:
    """The hand is no role of a held-tool step, but still an object of the trace: it grips the knife all
    along, and the knife, bound as each step's tool, touches the cucumber once and the carrot twice."""
    path = tmp_path / "held.jsonl"
    result = traced(path, TASKS / "slice_and_chop.yaml")
    assert result.success
    records = _records(path)
    assert all(not list(VALIDATOR.iter_errors(r)) for r in records)
    assert records[0]["objects"] == ["hand", "table", "knife", "cucumber", "carrot"]
    steps = [r["bindings"] for r in records if r["event"] == "step"]
    assert [s["tool"] for s in steps] == ["knife", "knife"]
    snapshots = [r for r in records if r["event"] == "snapshot"]
    assert all(["hand", "knife"] in s["touching"] for s in snapshots)
    chain = observed_chain(path).sec
    rows = {str(p): "".join(row) for p, row in zip(chain.pairs, chain.rows, strict=True)}
    # Only the knife's strokes change anything: the hand never lets go of it, it never meets the table.
    assert set(rows) == {"cucumber-knife", "carrot-knife"}
    assert rows["cucumber-knife"].count("NT") == 1
    assert rows["carrot-knife"].count("NT") == 2
