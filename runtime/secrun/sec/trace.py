"""Chains read back from a run's trace (docs/trace.md): the observed SEC over every pair of scene objects.

A trace (format ``secrun-trace``, version :data:`TRACE_VERSION`) opens with a ``header`` line naming the
action, the scene, the seed, the role bindings and every scene object; its ``snapshot`` lines say, at every
change of any pair's relation and at least :data:`secrun.sec.trace.SNAPSHOT_RATE` times per second of sim
time, which objects touch and which are hidden from the camera. The relation of a pair in a snapshot is A
when either object is ``absent``, T when the pair is listed ``touching``, else N.

:func:`read_samples` turns the snapshots into :func:`secrun.sec.observe`'s samples; :func:`observed_chain`
builds the chain, over object pairs (``cup-table``) or, with ``roles``, over the action's role pairs
(``obj1-place``) with its dont_care rows marked, so that ``observed.sec.core()`` compares with the action
file's ``core()``. Only the standard library reads the file: this layer knows nothing of the writer
(:mod:`secrun.report.trace`), which takes its format name and version from here.
"""

from __future__ import annotations

import json
from collections.abc import Iterator
from itertools import combinations
from pathlib import Path
from typing import Any

from secrun.exceptions import TraceFormatError
from secrun.sec.chain import Sec
from secrun.sec.observed import Observed, Sample, observe
from secrun.sec.pair import Pair
from secrun.spec import PAIR_NAMES, RelationType

#: The format name and version a trace's header states; a reader refuses any other.
TRACE_FORMAT = "secrun-trace"
TRACE_VERSION = 2
#: Periodic snapshots per second of sim time [Hz] (besides one at every relation change).
SNAPSHOT_RATE = 20
#: Samples a new value must be seen on before the observed chain takes it (a one-tick flicker never shows).
DEBOUNCE = 2


def _records(path: Path) -> Iterator[dict[str, Any]]:
    """Every whole line as a JSON object; the first must be the header of this version."""
    whole = 0
    with path.open(encoding="utf-8") as file:
        for number, line in enumerate(file, start=1):
            if not line.endswith("\n"):
                break  # cut off mid-write by a kill: the trace is valid up to its last whole line
            try:
                record = json.loads(line[:-1])  # without its newline, so a column is the line's
            except json.JSONDecodeError as err:
                raise TraceFormatError(
                    path, number, err.colno, "not-a-trace", f"not a JSON line ({err.msg}): not a JSONL trace"
                ) from err
            if number == 1:
                check_header(record, path)
            if not isinstance(record, dict) or not isinstance(record.get("event"), str):
                raise TraceFormatError(
                    path, number, 1, "not-a-trace", "not a trace record (a JSON object with an `event`)"
                )
            whole = number
            yield record
    if not whole:
        raise _old(path, "it holds no whole line")


def _old(path: Path, why: str) -> TraceFormatError:
    return TraceFormatError(
        path,
        1,
        1,
        "old-trace",
        f"{why}, so this is no {TRACE_FORMAT} of version {TRACE_VERSION}: an older secrun wrote it, or it "
        "is no secrun trace; run the action again with --trace to write one this secrun reads",
    )


def check_header(record: Any, path: str | Path = "TRACE") -> None:
    """Checks that ``record`` (a trace's first line) is the header of a trace this secrun reads.

    Raises:
        TraceFormatError: ``old-trace``, located at line 1 of ``path``: no header, another format or version.
    """
    if not isinstance(record, dict) or record.get("event") != "header":
        raise _old(Path(path), "its first line is not a `header` record")
    if record.get("format") != TRACE_FORMAT or record.get("version") != TRACE_VERSION:
        found = f"format {record.get('format')!r}, version {record.get('version')!r}"
        raise _old(Path(path), f"its header says {found}")


def trace_records(path: str | Path) -> Iterator[dict[str, Any]]:
    """The records of the trace at ``path``, in order, its header first; a last line cut off mid-write
    (a kill) is skipped.

    Raises:
        TraceFormatError: ``old-trace`` (line 1 is no header of this version) or ``not-a-trace`` (a line
            that is not a JSON object with an ``event``), located.
        OSError, UnicodeDecodeError: the file cannot be read as text.
    """
    return _records(Path(path))


def read_header(path: str | Path) -> dict[str, Any]:
    """The trace's header: ``action``, ``scene``, ``seed``, ``bindings``, ``objects``, ``snapshot_rate``.

    Raises:
        TraceFormatError: the file is empty or not a trace of this version.
    """
    for record in trace_records(path):
        return record
    raise _old(Path(path), "it is empty")


def trace_bindings(path: str | Path) -> dict[str, str]:
    """Role → object name, as the run bound them (``{"tool": "hand", "obj1": "cup", ...}``); roles the scene
    leaves unbound are not keys."""
    bindings = read_header(path).get("bindings") or {}
    return {role: name for role, name in bindings.items() if name is not None}


def samples_of(records: Iterator[dict[str, Any]] | list[dict[str, Any]]) -> list[Sample]:
    """:func:`read_samples` of records already read (the header first)."""
    records = iter(records)
    header = next(records)
    objects = list(header.get("objects") or [])
    pairs = [Pair(a, b) for a, b in combinations(objects, 2)]
    samples: list[Sample] = []
    for record in records:
        if record["event"] != "snapshot":
            continue
        absent = set(record["absent"])
        touching = {Pair(a, b) for a, b in record["touching"]}
        samples.append(
            (
                float(record["t"]),
                {
                    p: "A" if p.first in absent or p.second in absent else "T" if p in touching else "N"
                    for p in pairs
                },
            )
        )
    return samples


def read_samples(path: str | Path) -> list[Sample]:
    """The trace's snapshots as samples for :func:`secrun.sec.observe`: ``(t [s], {Pair: "N"|"T"|"A"})``,
    every pair of the header's objects in each.

    Raises:
        TraceFormatError: not a trace of this version.
    """
    return samples_of(trace_records(path))


def observed_chain(
    path: str | Path, *, debounce: int = DEBOUNCE, roles: bool = False, drop_static: bool = True
) -> Observed:
    """The chain the run's snapshots show, rows that never change dropped.

    Args:
        path: the trace.
        debounce: consecutive snapshots a new value must be seen on (1: none).
        roles: relabel the rows by the header's bindings (``cup-table`` → ``obj1-place``), keep only the
            role pairs (of the roles the scene binds), and mark the rows the action's ``start`` record types
            ``dont_care``.
        drop_static: drop the rows that never change; False keeps them (an action file's constant rows, say
            ``obj2-place`` held T throughout, then have their observed partner).

    Returns:
        The chain (named after the action) and the time each of its columns began [s].

    Raises:
        TraceFormatError: not a trace of this version.
        ChainError: a trace with no snapshots, or a bad ``debounce``.
    """
    records = list(trace_records(path))
    header = records[0]
    observed = observe(samples_of(records), debounce=debounce, name=str(header.get("action", "")))
    sec = observed.sec
    if roles:
        role_of = {name: role for role, name in trace_bindings(path).items()}
        sec = sec.select(p for p in sec.pairs if p.first in role_of and p.second in role_of)
        sec = sec.relabelled(role_of)
        start = next((r for r in records if r["event"] == "start"), {})
        types = start.get("types") or []
        dont_care = {
            Pair.parse(name)
            for name, kind in zip(PAIR_NAMES, types, strict=False)
            if kind == RelationType.DONT_CARE.value
        }
        sec = Sec(sec.pairs, sec.rows, frozenset(dont_care & set(sec.pairs)), sec.name)
    keep = sec.kept_columns(drop_static=drop_static)
    return Observed(sec.compressed(drop_static=drop_static), tuple(observed.times[j] for j in keep))


__all__ = (
    "DEBOUNCE",
    "SNAPSHOT_RATE",
    "TRACE_FORMAT",
    "TRACE_VERSION",
    "check_header",
    "observed_chain",
    "read_header",
    "trace_records",
    "read_samples",
    "samples_of",
    "trace_bindings",
)
