"""``secrun plot``: a run's failure picture from its trace, the timeline it is drawn from, and bad input."""

from __future__ import annotations

import json
import re
import struct
import xml.etree.ElementTree as ET
from pathlib import Path
from typing import Any

import pytest

from secrun.cli import main
from secrun.paths import ACTIONS
from secrun.report.plot import figure
from secrun.report.timeline import (
    Segment,
    StateSpan,
    fault_marks,
    headline,
    mismatch_spans,
    primitive_spans,
    state_spans,
    timeline,
)
from secrun.report.trace import read_trace
from secrun.report.trace_records import read_records
from tests.support.data import ONTO_THE_BUCKET

PUT_ON = ACTIONS / "put_on.yaml"
KNOCK = "knock@S3:role=obj2,after=1"
PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"


@pytest.fixture(scope="module")
def knock_trace(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """put_on with its bucket knocked off the table in S3: a constant violation of R6."""
    path = tmp_path_factory.mktemp("plot") / "knock.jsonl"
    assert main([str(PUT_ON), "--scene", "--inject", KNOCK, "--trace", str(path)]) == 1
    return path


@pytest.fixture(scope="module")
def success_trace(tmp_path_factory: pytest.TempPathFactory) -> Path:
    path = tmp_path_factory.mktemp("plot") / "success.jsonl"
    assert main([str(PUT_ON), "--scene", "--trace", str(path)]) == 0
    return path


def _plot(trace: Path, out: Path, capsys: pytest.CaptureFixture[str]) -> None:
    capsys.readouterr()
    assert main(["plot", str(trace), "-o", str(out)]) == 0
    assert capsys.readouterr().out == f"wrote {out}\n"


def _svg_texts(path: Path) -> list[str]:
    """The strings of an SVG matplotlib wrote: it draws text as glyph paths and keeps each in a comment."""
    root = ET.parse(path).getroot()
    assert root.tag.endswith("svg")
    return re.findall(r"<!-- (.*?) -->", path.read_text(), flags=re.S)


def _failure(records: list[dict[str, Any]]) -> dict[str, Any]:
    return next(r for r in records if r["event"] == "failure")


# -- the picture -------------------------------------------------------------------------------------------


def test_a_failed_run_plots_to_png(
    knock_trace: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    out = tmp_path / "failure.png"
    _plot(knock_trace, out, capsys)
    data = out.read_bytes()
    assert data.startswith(PNG_SIGNATURE)
    width, height = struct.unpack(">II", data[16:24])  # the IHDR chunk follows the signature
    assert 1800 < width < 2600 and 800 < height < 1300, (width, height)
    assert len(data) > 50_000


def test_a_failed_run_plots_to_svg_with_its_fault_failure_and_sentence(
    knock_trace: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    out = tmp_path / "failure.svg"
    _plot(knock_trace, out, capsys)
    texts = _svg_texts(out)
    failure = _failure(list(read_trace(knock_trace)))
    assert "put_on: FAILED, constant violation in S3 at 4.02 s" in texts
    assert f"fault {KNOCK} · onset 3.96 s, cleared 3.98 s" in texts
    assert "failure: constant violation in S3 during move(above_obj2)" in texts
    # The callout at the row at fault, and every lane's label.
    assert "R6 is N (vision), expected T" in texts
    assert {"R1 r(tool,obj1)", "R6 r(obj2,place)", "dont_care, vision (ignored)", "constant, vision"} <= set(
        texts
    )
    # The caption is the failure's sentence, wrapped over lines.
    caption = " ".join(t for t in texts if t.startswith("Constant violation:") or t in failure["sentence"])
    assert f"Constant violation: {failure['sentence']}" in caption


def test_svg_output_is_deterministic(
    knock_trace: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    a, b = tmp_path / "a.svg", tmp_path / "b.svg"
    _plot(knock_trace, a, capsys)
    _plot(knock_trace, b, capsys)
    assert a.read_bytes() == b.read_bytes()


def test_a_successful_run_plots_as_a_success(
    success_trace: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    out = tmp_path / "success.svg"
    _plot(success_trace, out, capsys)
    texts = _svg_texts(out)
    end = next(r for r in read_records(success_trace) if r["event"] == "end")
    assert any(t.startswith(f"put_on: SUCCESS in {end['t']:.2f} s (S5 reached at") for t in texts), texts[:20]
    assert any(t.startswith("Success: every column of the chain was observed") for t in texts)
    assert not any(t.startswith(("failure:", "fault ")) for t in texts)
    assert {"S1", "S2", "S3", "S4", "S5"} <= set(texts)


def test_a_trace_cut_mid_line_still_plots(
    knock_trace: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    lines = knock_trace.read_text().splitlines(keepends=True)
    whole = 14
    cut = tmp_path / "cut.jsonl"
    # What a kill leaves: whole lines, then half of the next one, no newline.
    cut.write_text("".join(lines[:whole]) + lines[whole][: len(lines[whole]) // 2])
    events = [json.loads(line) for line in lines[1:whole] if '"snapshot"' not in line]
    assert len(read_records(cut)) == len(events)
    out = tmp_path / "cut.svg"
    _plot(cut, out, capsys)
    texts = _svg_texts(out)
    last = events[-1]
    assert f"put_on: CUT OFF in {last['state']} at {last['t']:.2f} s (the trace has no end record)" in texts
    assert not any(t.startswith("failure:") for t in texts)


def test_the_figure_marks_the_failure_at_its_rows_and_the_fault_at_its_onset(knock_trace: Path) -> None:
    records = read_records(knock_trace)
    failure = _failure(records)
    ax = figure(records).axes[0]
    markers = {
        (float(line.get_xdata()[0]), round(-float(line.get_ydata()[0])))
        for line in ax.lines
        if line.get_marker() == "o"
    }
    assert markers == {(failure["time"], m["row"]) for m in failure["mismatches"]} == {(4.02, 5)}
    dashed = {float(line.get_xdata()[0]) for line in ax.lines if line.get_linestyle() == "--"}
    assert dashed == {3.96}


# -- the timeline the picture is drawn from -----------------------------------------------------------------


def _record(event: str, t: float, state: str, relations: str, /, **data: Any) -> dict[str, Any]:
    """One event line; ``data`` may hold a failure's own ``state``."""
    return {"event": event, "t": t, "state": state, "relations": relations, **data}


def _put_on_records(*lines: dict[str, Any]) -> list[dict[str, Any]]:
    """put_on's start record (its real chain) followed by ``lines``."""
    start = _record(
        "start",
        0.0,
        "S1",
        "------",
        action="put_on",
        states=["S1", "S2", "S3", "S4", "S5"],
        columns=["NNNNTT", "TNNNTT", "TNNNNT", "TNNTNT", "NNNTNT"],
        types=["variable", "dont_care", "dont_care", "variable", "variable", "constant"],
        sensors=["tactile", "vision", "force", "vision", "vision", "vision"],
    )
    return [start, *lines]


def test_timeline_and_states_follow_the_relation_changes_and_transitions() -> None:
    records = _put_on_records(
        _record("relations", 0.04, "S1", "NNNNTT", rows=[0, 1, 2, 3, 4, 5]),
        _record("relations", 1.0, "S1", "TNNNTT", rows=[0]),
        _record("transition", 1.0, "S1", "TNNNTT", **{"from": "S1", "to": "S2", "rows": [0]}),
        _record("relations", 2.0, "S2", "TNNNNT", rows=[4]),
        _record("transition", 2.0, "S2", "TNNNNT", **{"from": "S2", "to": "S3", "rows": [4]}),
        _record("relations", 2.5, "S3", "TNNNNN", rows=[5]),
    )
    rows = timeline(records)
    assert rows[0] == [Segment(0.0, 0.04, "-"), Segment(0.04, 1.0, "N"), Segment(1.0, 2.5, "T")]
    assert rows[3] == [Segment(0.0, 0.04, "-"), Segment(0.04, 2.5, "N")]
    # The change at the very end (the one a monitor fails on) is there, with no length.
    assert rows[5] == [Segment(0.0, 0.04, "-"), Segment(0.04, 2.5, "T"), Segment(2.5, 2.5, "N")]
    assert state_spans(records) == [
        StateSpan(0.0, 1.0, "S1", 0),
        StateSpan(1.0, 2.0, "S2", 1),
        StateSpan(2.0, 2.5, "S3", 2),
    ]
    # R6 read N at the very end: no stretch of time, so nothing to hatch.
    assert mismatch_spans(records) == [[]] * 6


def test_mismatches_are_the_values_the_state_does_not_allow() -> None:
    # The bucket is gone from the first reading: R4 and R6 read A until the precondition fails.
    failure = {"kind": "precondition", "state": "S1", "index": 0, "time": 0.5, "sentence": "..."}
    mismatches = [
        {"row": 3, "expected": ["N"], "observed": "A"},
        {"row": 5, "expected": ["T"], "observed": "A"},
    ]
    precondition = _put_on_records(
        _record("relations", 0.04, "S1", "NANATA", rows=[0, 1, 2, 3, 4, 5]),
        _record("failure", 0.5, "S1", "NANATA", mismatches=mismatches, primitive=None, **failure),
    )
    assert mismatch_spans(precondition) == [[], [], [], [(0.04, 0.5)], [], [(0.04, 0.5)]]
    # In S2 the machine allows its own column and, for the change it awaits (R5 T→N), the next one's; a
    # dont_care row anything. R4 reading A and the constant R6 leaving T are mismatches until the end.
    ignored = _put_on_records(
        _record("relations", 0.04, "S1", "NNNNTT", rows=[0, 1, 2, 3, 4, 5]),
        _record("relations", 1.0, "S1", "TNNNTT", rows=[0]),
        _record("transition", 1.0, "S1", "TNNNTT", **{"from": "S1", "to": "S2", "rows": [0]}),
        _record("relations", 1.5, "S2", "TANATT", rows=[1, 3]),
        _record("relations", 2.0, "S2", "TANANT", rows=[4]),
        _record("relations", 2.2, "S2", "TANANN", rows=[5]),
        _record("primitive_end", 2.5, "S2", "TANANN", primitive="move(lifted)"),
    )
    assert mismatch_spans(ignored) == [[], [], [], [(1.5, 2.5)], [], [(2.2, 2.5)]]


def test_the_real_timeline_changes_exactly_where_the_trace_says(knock_trace: Path) -> None:
    records = read_records(knock_trace)
    events = [r for r in records if r["event"] != "summary"]
    end = events[-1]["t"]
    changes: list[list[float]] = [[] for _ in range(6)]
    before = events[0]["relations"]
    for r in (r for r in events if r["event"] == "relations"):
        for row in r["rows"]:
            assert r["relations"][row] != before[row]
            changes[row].append(r["t"])
        before = r["relations"]
    for row, segments in enumerate(timeline(records)):
        assert [s.t0 for s in segments[1:]] == changes[row]
        assert segments[0].t0 == 0.0 and segments[-1].t1 == end
        assert all(a.t1 == b.t0 and a.value != b.value for a, b in zip(segments, segments[1:], strict=False))
        assert segments[-1].value == events[-1]["relations"][row]
    failure = _failure(records)
    assert [timeline(records)[m["row"]][-1].value for m in failure["mismatches"]] == ["N"]
    assert [s.state for s in state_spans(records)] == ["S1", "S2", "S3"]


def test_primitives_and_faults_as_the_run_met_them(knock_trace: Path) -> None:
    records = read_records(knock_trace)
    started = [r["primitive"] for r in records if r["event"] == "primitive_start"]
    spans = primitive_spans(records)
    assert [s.label for s in spans] == started
    assert all(s.t0 <= s.t1 for s in spans)
    # The run failed while move(above_obj2) ran: it is cut short at the failure.
    assert spans[-1].label == "move(above_obj2)" and spans[-1].t1 == 4.02
    [mark] = fault_marks(records)
    assert (mark.fault, mark.t, mark.clear) == (KNOCK, 3.96, 3.98)
    assert headline(records) == "put_on: FAILED, constant violation in S3 at 4.02 s"


def test_a_fault_armed_but_never_triggered_is_listed_from_the_summary(knock_trace: Path) -> None:
    records = read_records(knock_trace)
    summary = {**records[-1], "faults": [*records[-1]["faults"], {"fault": "stall@S5", "onset": None}]}
    marks = fault_marks([*records[:-1], summary])
    assert [m.fault for m in marks] == [KNOCK, "stall@S5"]
    assert marks[1].label == "stall@S5 · armed, never triggered"


# -- bad input: one line on stderr, exit 2 ------------------------------------------------------------------


def _write(path: Path, text: str | bytes) -> Path:
    if isinstance(text, bytes):
        path.write_bytes(text)
    else:
        path.write_text(text)
    return path


def _bad_middle_line(knock: Path, folder: Path) -> Path:
    lines = knock.read_text().splitlines(keepends=True)
    lines[2] = '{"event": "relations", "t": 0.1,\n'
    return _write(folder / "bad_line.jsonl", "".join(lines))


def _older(knock: Path, folder: Path) -> Path:
    """A trace as secrun wrote them before format 2: no header, the ``start`` record first."""
    lines = knock.read_text().splitlines(keepends=True)
    return _write(folder / "older.jsonl", "".join(line for line in lines[1:] if '"snapshot"' not in line))


def _other_version(knock: Path, folder: Path) -> Path:
    lines = knock.read_text().splitlines(keepends=True)
    header = json.loads(lines[0])
    header["version"] = 1
    return _write(folder / "v1.jsonl", json.dumps(header) + "\n" + "".join(lines[1:]))


def _no_columns(knock: Path, folder: Path) -> Path:
    lines = knock.read_text().splitlines(keepends=True)
    start = json.loads(lines[1])
    del start["columns"]
    return _write(folder / "no_columns.jsonl", lines[0] + json.dumps(start) + "\n" + "".join(lines[2:]))


BAD_TRACES = {
    "missing": (lambda knock, folder: folder / "nowhere.jsonl", "nowhere.jsonl: no such trace file"),
    "a folder": (lambda knock, folder: folder, "cannot read"),
    "binary": (lambda knock, folder: _write(folder / "t.jsonl", PNG_SIGNATURE + b"\xff\xfe\n"), "not UTF-8"),
    "a bad line in the middle": (_bad_middle_line, "bad_line.jsonl:3:33: not-a-trace: not a JSON line"),
    "written by an older secrun": (_older, "older.jsonl:1:1: old-trace: its first line is not a `header`"),
    "another version": (_other_version, "v1.jsonl:1:1: old-trace: its header says format 'secrun-trace', "),
    "no chain in its start": (_no_columns, "no_columns.jsonl:2: the first event is not a `start` record"),
    "not a trace": (lambda knock, folder: _write(folder / "x.jsonl", '{"a": 1}\n'), "no secrun trace"),
    "empty": (lambda knock, folder: _write(folder / "e.jsonl", ""), "e.jsonl:1:1: old-trace: it holds no"),
}


@pytest.mark.parametrize("case", BAD_TRACES)
def test_a_bad_trace_exits_2_with_one_line(
    case: str, knock_trace: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    make, message = BAD_TRACES[case]
    folder = tmp_path / "in"
    folder.mkdir()
    trace = make(knock_trace, folder)
    out = tmp_path / "out.png"
    capsys.readouterr()
    assert main(["plot", str(trace), "-o", str(out)]) == 2
    captured = capsys.readouterr()
    assert captured.out == "" and captured.err.count("\n") == 1, captured.err
    assert message in captured.err and captured.err.startswith("secrun: ")
    assert not out.exists()


@pytest.mark.parametrize(
    ("output", "message"),
    [
        ("no_such_folder/failure.png", "the folder"),
        ("failure.jpg", "choose .png or .svg"),
        ("failure", "choose .png or .svg"),
    ],
)
def test_a_bad_output_exits_2_with_one_line(
    output: str, message: str, knock_trace: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    out = tmp_path / output
    capsys.readouterr()
    assert main(["plot", str(knock_trace), "-o", str(out)]) == 2
    captured = capsys.readouterr()
    assert captured.out == "" and captured.err.count("\n") == 1, captured.err
    assert message in captured.err and str(out) in captured.err
    assert not out.exists()


def test_plot_needs_its_output(knock_trace: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["plot", str(knock_trace)]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "-o/--output" in err


@pytest.fixture(scope="module")
def task_trace(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A task whose first step (pick_place) fails in S3: the trace of a task, whose step 1 never started."""
    path = tmp_path_factory.mktemp("plot") / "task.jsonl"
    assert main(["task", str(ONTO_THE_BUCKET), "--trace", str(path)]) == 1
    return path


def test_a_task_trace_is_drawn_one_step_at_a_time_on_the_steps_clock(
    task_trace: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    records = read_records(task_trace, step=1)
    assert records[0]["event"] == "start" and records[0]["t"] == 0.0
    assert {r.get("step") for r in records if r["event"] != "summary"} == {0}
    failure = next(r for r in records if r["event"] == "failure")
    # the failure's own time (the step's clock) is where the picture marks it, on the step's axis
    assert failure["t"] == pytest.approx(failure["time"], abs=1e-6)
    assert headline(records).startswith("pick_place: FAILED, postcondition in S3")
    out = tmp_path / "step1.svg"
    capsys.readouterr()
    assert main(["plot", str(task_trace), "-o", str(out), "--step", "1"]) == 0
    texts = " ".join(_svg_texts(out))
    assert "step 1 of task onto_the_bucket" in texts and "no summary record" not in texts


@pytest.mark.parametrize(
    ("step", "says"),
    [
        (None, "whose steps are 1 pick_place, 2 put_on; no step is chosen: draw one step with --step N"),
        ("2", "step 2 of task 'onto_the_bucket' never started (an earlier one failed)"),
        ("0", "it has no step 0: draw one step with --step N"),
        ("7", "it has no step 7: draw one step with --step N"),
    ],
)
def test_a_task_trace_without_a_step_it_ran_is_one_line_exit_2(
    task_trace: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str], step: str | None, says: str
) -> None:
    capsys.readouterr()
    argv = ["plot", str(task_trace), "-o", str(tmp_path / "x.png"), *(["--step", step] if step else [])]
    assert main(argv) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and says in err and not (tmp_path / "x.png").exists()


def test_a_step_of_a_single_actions_trace_is_refused(
    success_trace: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    capsys.readouterr()
    assert main(["plot", str(success_trace), "-o", str(tmp_path / "x.png"), "--step", "1"]) == 2
    assert "this is the trace of one action, not of a task" in capsys.readouterr().err
