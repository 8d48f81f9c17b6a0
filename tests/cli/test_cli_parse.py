"""``secrun parse``: the fragments and their labels beside the ground truth, as text and JSON; bad input
one located line, exit 2. The traces are written from made-up chained tasks (secrun.sec.chained) in the
trace format, so no physics runs here (tests/docs/test_docs_parse.py parses a real task's trace)."""

from __future__ import annotations

import json
import re
import shutil
from pathlib import Path

import numpy as np
import pytest

from secrun.cli import main
from secrun.paths import ACTIONS
from secrun.sec.chained import Chained, chained_task, held_tool_actions
from secrun.sec.files import library_chains
from secrun.sec.recognise import library_models, model_of
from secrun.sec.trace import SNAPSHOT_RATE, TRACE_FORMAT, TRACE_VERSION

LIBRARY = library_chains(ACTIONS)
MODELS = library_models(LIBRARY)
BY_NAME = {s.name: s for s in LIBRARY}


def write_trace(task: Chained, path: Path) -> Path:
    """The task as a trace: the header, a step line per step, a snapshot per sample."""
    lines = [
        {
            "event": "header",
            "format": TRACE_FORMAT,
            "version": TRACE_VERSION,
            "action": "made_up",
            "scene": None,
            "seed": None,
            "bindings": {"tool": None, "obj1": None, "obj2": None, "place": None},
            "objects": list(task.objects),
            "snapshot_rate": SNAPSHOT_RATE,
        }
    ]
    steps = list(task.steps)
    for t, relations in task.samples:
        while steps and steps[0].start <= t:
            step = steps.pop(0)
            lines.append(
                {
                    "event": "step",
                    "t": t,
                    "index": step.index,
                    "action": step.action,
                    "bindings": dict(step.bindings),
                }
            )
        hidden = [
            o for o in task.objects if all(v == "A" for p, v in relations.items() if o in (p.first, p.second))
        ]
        touching = sorted(sorted((p.first, p.second)) for p, v in relations.items() if v == "T")
        lines.append({"event": "snapshot", "t": t, "touching": touching, "absent": sorted(hidden)})
    path.write_text("".join(json.dumps(line) + "\n" for line in lines), encoding="utf-8")
    return path


@pytest.fixture
def task_trace(tmp_path: Path) -> tuple[Chained, Path]:
    rng = np.random.default_rng(5)
    task = chained_task(
        LIBRARY, 5, rng, plan=[BY_NAME["put_on"], BY_NAME["hide"]], held=held_tool_actions(ACTIONS)
    )
    return task, write_trace(task, tmp_path / "task.jsonl")


def _run(capsys: pytest.CaptureFixture[str], *argv: str) -> tuple[int, str, str]:
    code = main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


def test_parse_prints_each_fragment_beside_its_step(capsys, task_trace) -> None:
    task, trace = task_trace
    code, out, err = _run(capsys, "parse", str(trace))
    assert (code, err) == (0, "")
    assert re.search(r"manipulator 1 \(hand\)", out), out
    for step in task.steps:
        label = re.escape(model_of(step.action, MODELS))
        assert re.search(rf"{label}\s+100\.0\s+{step.index + 1}: {step.action} .*✓", out), out
    assert f"recognition {len(task.steps)} of {len(task.steps)} steps (100 %)" in out


def test_parse_json_holds_fragments_steps_and_measures(capsys, task_trace) -> None:
    task, trace = task_trace
    code, out, _ = _run(capsys, "parse", str(trace), "--format", "json", "--noise", "0.02", "--seed", "3")
    assert code == 0
    record = json.loads(out)
    assert record["manipulator"]["object"] == "hand" and record["manipulator"]["found"]
    assert [s["action"] for s in record["steps"]] == [s.action for s in task.steps]
    assert all(s["correct"] for s in record["steps"]) and record["recognition_accuracy"] == 1.0
    assert len(record["fragments"]) == len(task.steps) and record["frame_accuracy"] > 0.85
    assert record["noise"] == 0.02 and len(record["segments"]) > len(task.objects)  # fresh noise ids
    again = json.loads(
        _run(capsys, "parse", str(trace), "--format", "json", "--noise", "0.02", "--seed", "3")[1]
    )
    assert again == record


def test_parse_against_a_library_without_an_action_says_unknown(capsys, task_trace, tmp_path) -> None:
    _, trace = task_trace
    library = tmp_path / "library"
    library.mkdir()
    for path in ACTIONS.glob("*.yaml"):
        if path.stem != "hide":
            shutil.copy(path, library / path.name)
    shutil.copytree(ACTIONS.parent / "schemas", tmp_path / "schemas")
    code, out, _ = _run(capsys, "parse", str(trace), "--library", str(library))
    assert code == 0
    assert re.search(r"Unknown[^\n]*\s\d+\.\d\s+\d: hide .*✓", out), out


def _one_located_line(err: str, path: Path, code: str) -> None:
    lines = err.strip().splitlines()
    assert len(lines) == 1, err
    assert re.fullmatch(rf"secrun: {re.escape(str(path))}:\d+:\d+: {code}: .+", lines[0]), err


def test_a_missing_trace_is_one_located_line(capsys, tmp_path) -> None:
    code, _, err = _run(capsys, "parse", str(tmp_path / "none.jsonl"))
    assert code == 2
    _one_located_line(err, tmp_path / "none.jsonl", "no-trace")


def test_a_file_that_is_no_trace_is_one_located_line(capsys, tmp_path) -> None:
    path = tmp_path / "x.jsonl"
    path.write_text('{"event": "start"}\n', encoding="utf-8")
    code, _, err = _run(capsys, "parse", str(path))
    assert code == 2
    _one_located_line(err, path, "old-trace")


def test_a_bad_snapshot_is_located_at_its_line(capsys, task_trace) -> None:
    _, trace = task_trace
    lines = trace.read_text(encoding="utf-8").splitlines()
    lines[4] = json.dumps({"event": "snapshot", "t": 0.2, "touching": [["hand", "nobody"]], "absent": []})
    trace.write_text("\n".join(lines) + "\n", encoding="utf-8")
    code, _, err = _run(capsys, "parse", str(trace))
    assert code == 2
    _one_located_line(err, trace, "bad-snapshot")
    assert f"{trace}:5:1:" in err


@pytest.mark.parametrize(("option", "value"), [("--noise", "1.5"), ("--noise", "x"), ("--format", "xml")])
def test_bad_options_are_one_line(capsys, task_trace, option: str, value: str) -> None:
    _, trace = task_trace
    code, _, err = _run(capsys, "parse", str(trace), option, value)
    assert code == 2 and len(err.strip().splitlines()) == 1, err


def test_a_binary_file_is_one_located_line(capsys, tmp_path) -> None:
    path = tmp_path / "x.jsonl"
    path.write_bytes(b"\xff\xfe\x00garbage\n")
    code, _, err = _run(capsys, "parse", str(path))
    assert code == 2
    _one_located_line(err, path, "not-a-trace")


def test_a_missing_library_folder_is_one_line(capsys, task_trace, tmp_path) -> None:
    _, trace = task_trace
    code, _, err = _run(capsys, "parse", str(trace), "--library", str(tmp_path / "nowhere"))
    assert code == 2 and len(err.strip().splitlines()) == 1 and "no such folder" in err, err
