"""A trace's event records as the failure picture reads them, checked, one action's or one task step's.

:func:`read_records` reads a trace's events (the header and the snapshots left out) and checks that they
hold what :mod:`secrun.report.timeline` and :mod:`secrun.report.plot` read (:func:`check_records`); a task's
trace (``secrun task --trace``) is read one step at a time, on that step's own clock.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path
from typing import Any

from secrun.exceptions import SecrunError
from secrun.report.timeline import Chain
from secrun.report.trace import read_trace

__all__ = ("check_records", "read_records")

#: Fields each kind of record must carry for the picture (every event line also has ``t`` and ``relations``).
_REQUIRED: dict[str, tuple[str, ...]] = {
    "start": ("action", "states", "columns", "types", "sensors"),
    "transition": ("to",),
    "primitive_start": ("primitive",),
    "retry": ("attempt",),
    "fault": ("phase", "fault"),
    "failure": ("kind", "state", "index", "time", "mismatches", "sentence"),
}


def read_records(path: str | Path, step: int | None = None) -> list[dict[str, Any]]:
    """The event records of the trace at ``path`` (its ``start`` first, its ``summary`` last; the header and
    the snapshots left out), checked for what the picture needs.

    A last line cut off mid-write (the run was killed) is dropped, as :func:`read_trace` does.

    Args:
        path: the trace.
        step: for a task's trace (``secrun task --trace``), the step whose records to read, counted from 1
            as ``secrun task`` reports steps (the trace's ``index`` is step − 1); None for a single action's
            trace.

    Raises:
        TraceFormatError: ``PATH:1:1: old-trace: ...``: the file is empty or has no header of this trace
            version (an older secrun wrote it); ``not-a-trace``: a line is not a JSON object.
        SecrunError: the file is missing or unreadable, or its records lack what the picture reads
            (``PATH:LINE: what is wrong``); a task's trace without ``step``, or a step it has not.
    """
    path = Path(path)
    if not path.exists():
        raise SecrunError(f"{path}: no such trace file")
    records: list[dict[str, Any]] = []
    lines: list[int] = []
    header: dict[str, Any] = {}
    try:
        for line, record in enumerate(read_trace(path), start=1):
            if record["event"] == "header":
                header = record
            elif record["event"] != "snapshot":
                records.append(record)
                lines.append(line)
    except UnicodeDecodeError as err:
        raise SecrunError(f"{path}: cannot read: not UTF-8 text, so not a JSONL trace") from err
    except OSError as err:
        raise SecrunError(f"{path}: cannot read: {err.strerror or err}") from err
    records, lines = _of_step(path, header, records, lines, step)
    try:
        check_records(records, lines)
    except SecrunError as err:
        raise SecrunError(f"{path}:{err}") from err
    return records


def _of_step(
    path: Path, header: dict[str, Any], records: list[dict[str, Any]], lines: list[int], step: int | None
) -> tuple[list[dict[str, Any]], list[int]]:
    """The records of one step of a task's trace (each carries its ``step``), or all of an action's."""
    task = header.get("task")
    if not isinstance(task, dict):
        if step is not None:
            raise SecrunError(f"{path}: a step is chosen, but this is the trace of one action, not of a task")
        return records, lines
    steps = task.get("steps") if isinstance(task.get("steps"), list) else []
    listed = ", ".join(f"{i} {s.get('action')}" for i, s in enumerate(steps, start=1) if isinstance(s, dict))
    if step is None or not 1 <= step <= len(steps):
        asked = "no step is chosen" if step is None else f"it has no step {step}"
        raise SecrunError(
            f"{path}: the trace of task {task.get('name')!r}, whose steps are {listed}; {asked}: "
            "draw one step with --step N"
        )
    kept = [
        (r, n)
        for r, n in zip(records, lines, strict=True)
        if r.get("step") == step - 1 and r["event"] != "step"
    ]
    if not kept:
        raise SecrunError(
            f"{path}: step {step} of task {task.get('name')!r} never started (an earlier one failed)"
        )
    # The task's trace runs one clock through its steps, while a step's outcome and failure keep the step's
    # own (docs/trace.md): the picture is drawn on the step's clock, as a run of its action alone would be.
    t0 = kept[0][0].get("t")
    t0 = float(t0) if isinstance(t0, (int, float)) else 0.0
    out = [{**r, "t": r["t"] - t0} if isinstance(r.get("t"), (int, float)) else r for r, _ in kept]
    numbers = [n for _, n in kept]
    summary = next((r for r in records if r["event"] == "summary"), None)
    done = summary.get("steps") if summary is not None else None
    if (
        summary is not None
        and isinstance(done, list)
        and step <= len(done)
        and isinstance(done[step - 1], dict)
    ):
        out.append(
            {
                "event": "summary",
                "action": done[step - 1].get("action"),
                "scene": f"{header.get('scene')}, step {step} of task {task.get('name')}",
                "seed": summary.get("seed"),
                "faults": [],
                "success": done[step - 1].get("success"),
            }
        )
        numbers.append(lines[records.index(summary)])
    return out, numbers


def check_records(records: Sequence[dict[str, Any]], lines: Sequence[int] | None = None) -> None:
    """Checks that a trace's event records hold what the picture reads; the functions here assume they do.

    Args:
        records: the event records, ``start`` first (no header, no snapshots).
        lines: the line of each record in its file (default: numbered from 1).

    Raises:
        SecrunError: ``LINE: what is wrong``.
    """
    numbers = list(lines) if lines is not None else list(range(1, len(records) + 1))
    try:
        Chain.of(records)
    except SecrunError as err:
        raise SecrunError(f"{numbers[0] if numbers else 1}: {err}") from err
    first = records[0]
    for line, record in zip(numbers, records, strict=True):
        if not isinstance(record, dict) or not isinstance(record.get("event"), str):
            raise SecrunError(f"{line}: not a trace record (a JSON object with an `event`)")
        kind = record["event"]
        if kind == "summary":
            continue
        missing = [k for k in ("t", "relations", *_REQUIRED.get(kind, ())) if k not in record]
        if missing:
            raise SecrunError(f"{line}: the `{kind}` record has no {', '.join(missing)}")
        relations = record["relations"]
        six = relations is None or (isinstance(relations, str) and len(relations) == 6)
        if not isinstance(record["t"], (int, float)) or not six:
            raise SecrunError(f"{line}: `t` must be seconds and `relations` six letters, R1..R6")
        if kind == "failure" and not all(
            isinstance(m, dict) and m.get("row") in range(6) for m in record["mismatches"]
        ):
            raise SecrunError(f"{line}: each of the failure's mismatches needs a `row` from 0 to 5")
    states, columns = first["states"], first["columns"]
    six_rows = len(first["types"]) == len(first["sensors"]) == 6
    if len(columns) != len(states) or any(len(c) != 6 for c in columns) or not six_rows:
        raise SecrunError(
            f"{numbers[0]}: the `start` record needs one 6-letter column per state, 6 types and 6 sensors"
        )
    for line, record in zip(numbers, records, strict=True):
        if record["event"] == "transition" and record["to"] not in states:
            raise SecrunError(f"{line}: transition to {record['to']!r}, not a state of {', '.join(states)}")
