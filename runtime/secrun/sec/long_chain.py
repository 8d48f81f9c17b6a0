"""Unlabelled long chains (seed 001 §III-C, §IV-B): the SEC of a whole activity over every pair of things,
the things known only by segment ids.

A :class:`LongChain` is what the parser (:mod:`secrun.sec.parse`) reads: rows labelled by pairs of segment
ids (``1-3``, never a role or an object name), one column per change of any pair's relation, and when each
column began. The ground truth travels beside it and the parser never reads it: which object each segment
id is (``names``) and, for a task's trace, which action each step ran and when (``steps``).

Segment ids are numbered 1, 2, ... in the order of the trace header's ``objects``. Label noise, as the
seed's tracker makes it (a spoon's segment 3 shown as 13 while the hand passes over it), is a segment
switching to a fresh id for a few samples: during the switch its pairs under the old id are A (that
segment is gone) and the new id's pairs carry its relations; before and after, the new id is absent. It is
applied to the samples before they are compressed into columns, and drawn from a seeded generator.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from itertools import combinations
from pathlib import Path
from typing import Any

import numpy as np

from secrun.exceptions import ChainError, TraceFormatError
from secrun.sec.chain import Label, Sec
from secrun.sec.observed import Sample, observe
from secrun.sec.pair import Pair
from secrun.sec.trace import samples_of, trace_records
from secrun.spec import RelationValue

#: Samples a switched segment id lasts, at least and at most ("a few samples", seed 001 §IV-B).
NOISE_LENGTH = (1, 3)
#: The object every task's manipulator is (ground truth for the manipulator estimation rate).
HAND = "hand"


@dataclass(frozen=True)
class Step:
    """One action of a chained task as it was run (ground truth).

    Attributes:
        index: its place in the task (0-based).
        action: the action's name.
        bindings: role → object name.
        start: when it began [s]; it lasts until the next step begins (or the chain ends).
        end: when the next step began, or the end of the chain [s].
    """

    index: int
    action: str
    bindings: Mapping[str, str]
    start: float
    end: float


@dataclass(frozen=True)
class LongChain:
    """The chain of a long activity over segment ids, and its ground truth kept aside.

    Attributes:
        sec: rows labelled by pairs of segment ids; compressed (no two equal consecutive columns); rows
            that never change kept.
        times: when each column began [s].
        end: the time of the last sample [s] (where the last column ends).
        names: segment id → object name (noise ids: the object they stand for); ground truth.
        steps: the task's steps, when the trace has step records; ground truth.
        manipulators: the objects that count as the manipulator (ground truth): the hand, and a tool the hand
            holds from the first sample to the last (hand and knife move as one; the knife's rows are the
            ones that change, so Algorithm 1 rightly finds the knife).
    """

    sec: Sec
    times: tuple[float, ...]
    end: float
    names: Mapping[str, str] = field(default_factory=dict)
    steps: tuple[Step, ...] = ()
    manipulators: frozenset[str] = frozenset({HAND})

    @property
    def segments(self) -> tuple[str, ...]:
        """Every segment id that labels a row, by number."""
        ids = {s for p in self.sec.pairs for s in (p.first, p.second)}
        return tuple(sorted(ids, key=_number))

    def durations(self) -> np.ndarray:
        """How long each column lasts [s]."""
        return np.diff(np.array([*self.times, self.end], dtype=float))

    def column_at(self, time: float) -> int:
        """The column in force at ``time`` [s]."""
        return max(0, int(np.searchsorted(np.asarray(self.times), time, side="right")) - 1)

    def window(self, start: float, end: float) -> LongChain:
        """The part of the chain from ``start`` to ``end`` [s] (one step of a task, to learn from): the rows
        among the segments that touch or stop touching something in it (a hidden cup's rows with every
        thing that stands by are not part of hiding it), rows that never change in it dropped, equal
        columns merged; the steps that begin in it kept."""
        first, last = self.column_at(start), self.column_at(max(start, end - 1e-9))
        rows = [r[first : last + 1] for r in self.sec.rows]
        pairs = self.sec.pairs
        moving = [p for p, r in zip(pairs, rows, strict=True) if "T" in r and len(set(r)) > 1]
        active = {s for p in moving for s in (p.first, p.second)}
        kept = [(p, r) for p, r in zip(pairs, rows, strict=True) if {p.first, p.second} <= active]
        part = Sec(tuple(p for p, _ in kept), tuple(r for _, r in kept), frozenset(), self.sec.name)
        keep = part.kept_columns(drop_static=True)
        times = (max(start, self.times[first]), *self.times[first + 1 : last + 1])
        steps = tuple(s for s in self.steps if start <= s.start < end)
        return LongChain(
            part.compressed(drop_static=True),
            tuple(times[j] for j in keep),
            end,
            self.names,
            steps,
            self.manipulators,
        )

    def segment_of(self, name: str) -> str | None:
        """The first segment id that stands for object ``name`` (None: no such object)."""
        ids = sorted(self.names, key=_number)
        return next((s for s in ids if self.names[s] == name), None)


def _number(segment: str) -> int:
    return int(segment) if segment.isdigit() else 0


def segment_ids(objects: Sequence[str]) -> dict[str, str]:
    """Object name → segment id, ``"1"``, ``"2"``, ... in the order given."""
    return {name: str(i) for i, name in enumerate(objects, start=1)}


def _switches(count: int, segments: Sequence[str], rate: float, rng: np.random.Generator) -> list[dict]:
    """Per sample, which segment shows under which fresh id: a switch begins at a sample with probability
    ``rate`` and lasts :data:`NOISE_LENGTH` samples; one segment switches at a time."""
    shown: list[dict[str, str]] = [{} for _ in range(count)]
    fresh = len(segments) + 1
    k = 0
    while k < count:
        if rng.random() < rate:
            length = int(rng.integers(NOISE_LENGTH[0], NOISE_LENGTH[1] + 1))
            who = str(rng.choice(list(segments)))
            for j in range(k, min(count, k + length)):
                shown[j] = {who: str(fresh)}
            fresh += 1
            k += length
        else:
            k += 1
    return shown


def long_chain_of(
    samples: Sequence[tuple[float, Mapping[Any, RelationValue | str]]],
    objects: Sequence[str],
    *,
    steps: Sequence[Step] = (),
    noise: float = 0.0,
    seed: int = 0,
) -> LongChain:
    """The long chain of samples over object pairs (as :func:`secrun.sec.trace.samples_of` gives them).

    Args:
        samples: ``(t [s], {Pair(object, object): "N"|"T"|"A"})`` in time order (labels and values as
            :func:`secrun.sec.observe` takes them).
        objects: the scene's objects; segment ids follow this order.
        steps: the ground-truth steps, carried along.
        noise: per sample, the probability that a segment's id switches (0: none).
        seed: the seed of the noise.

    Raises:
        ChainError: no samples, or a noise rate outside [0, 1].
    """
    if not 0.0 <= noise <= 1.0:
        raise ChainError(f"label noise is a probability per sample, from 0 to 1, not {noise}")
    ids = segment_ids(objects)
    names = {s: n for n, s in ids.items()}
    switches = _switches(len(samples), list(ids.values()), noise, np.random.default_rng(seed))
    for shown in switches:
        for old, new in shown.items():
            names[new] = names[old]
    everyone = sorted(names, key=_number)
    pairs = [Pair(a, b) for a, b in combinations(everyone, 2)]
    frames: list[Sample] = []
    for (time, relations), shown in zip(samples, switches, strict=True):
        by_id = {
            Pair(ids[q.first], ids[q.second]): v
            for q, v in ((Pair.parse(p), v) for p, v in relations.items())
        }
        current: dict[Label, RelationValue | str] = dict.fromkeys(
            pairs, "A"
        )  # a noise id: absent but while shown
        for pair, value in by_id.items():
            if pair.first in shown or pair.second in shown:
                pair = pair.renamed(shown)  # the segment shows under its fresh id; its own is gone
            current[pair] = value
        frames.append((time, current))
    observed = observe(frames, pairs=pairs)
    end = float(samples[-1][0])
    return LongChain(observed.sec, observed.times, end, names, tuple(steps), _manipulators(samples))


def _manipulators(samples: Sequence[tuple[float, Mapping[Any, RelationValue | str]]]) -> frozenset[str]:
    """The hand, and whatever it touches in every sample: a tool it holds throughout (ground truth)."""
    held: set[str] | None = None
    for _, relations in samples:
        touched = set()
        for label, value in relations.items():
            pair = Pair.parse(label)
            if value == "T" and HAND in (pair.first, pair.second):
                touched.add(pair.second if pair.first == HAND else pair.first)
        held = touched if held is None else held & touched
    return frozenset({HAND, *(held or ())})


def task_steps(records: Sequence[Mapping[str, Any]], end: float) -> tuple[Step, ...]:
    """The steps a task's trace records (``step`` events with ``index``, ``action``, ``bindings``, ``t``),
    each lasting until the next begins; none for a single action's trace."""
    marks = [r for r in records if r.get("event") == "step"]
    starts = [float(r["t"]) for r in marks] + [end]
    return tuple(
        Step(
            int(r.get("index", k)),
            str(r["action"]),
            {k2: v for k2, v in (r.get("bindings") or {}).items() if v is not None},
            starts[k],
            starts[k + 1],
        )
        for k, r in enumerate(marks)
    )


def _check_snapshot(record: Mapping[str, Any], path: str | Path, line: int, objects: set[str]) -> None:
    """A snapshot that the chain can be read from: a time, touching pairs and absent objects of the header's.

    Raises:
        TraceFormatError: ``bad-snapshot``, located at its line.
    """
    touching, absent = record.get("touching"), record.get("absent")
    problem = None
    if not isinstance(record.get("t"), (int, float)) or isinstance(record.get("t"), bool):
        problem = "its `t` is not a number of seconds"
    elif not isinstance(touching, list) or not all(
        isinstance(p, list) and len(p) == 2 and set(p) <= objects and p[0] != p[1] for p in touching
    ):
        problem = "its `touching` is not a list of pairs of the header's objects"
    elif not isinstance(absent, list) or not set(absent) <= objects:
        problem = "its `absent` is not a list of the header's objects"
    if problem:
        raise TraceFormatError(path, line, 1, "bad-snapshot", f"a snapshot that cannot be read: {problem}")


def read_long_chain(path: str | Path, *, noise: float = 0.0, seed: int = 0) -> LongChain:
    """The long chain of a trace (a task's, or a single action's), with its ground truth.

    Raises:
        TraceFormatError: not a trace of this version, a header without objects, a snapshot that cannot
            be read, no snapshots at all (located: ``TRACE:line:col: code: message``).
        ChainError: a bad noise rate.
    """
    records = list(trace_records(path))
    header = records[0]
    objects = header.get("objects")
    if not isinstance(objects, list) or not all(isinstance(o, str) and o for o in objects):
        raise TraceFormatError(path, 1, 1, "bad-header", "the header's `objects` is not a list of names")
    if len(set(objects)) < 2:
        raise TraceFormatError(path, 1, 1, "bad-header", "the header names fewer than two objects: no pair")
    for line, record in enumerate(records, start=1):  # a record per whole line: its index is its line
        if record["event"] == "snapshot":
            _check_snapshot(record, path, line, set(objects))
    samples = samples_of(records)
    if not samples:
        raise TraceFormatError(
            path, len(records), 1, "no-snapshots", "the trace has no snapshot lines, so it shows no chain"
        )
    end = float(samples[-1][0])
    steps = task_steps(records, end)
    if not steps and header.get("action"):  # a single action's trace: the header says what ran
        bindings = {r: n for r, n in (header.get("bindings") or {}).items() if n is not None}
        steps = (Step(0, str(header["action"]), bindings, float(samples[0][0]), end),)
    return long_chain_of(samples, list(header.get("objects") or []), steps=steps, noise=noise, seed=seed)


__all__ = (
    "HAND",
    "NOISE_LENGTH",
    "LongChain",
    "Step",
    "long_chain_of",
    "read_long_chain",
    "segment_ids",
    "task_steps",
)
