"""Seed 000's action encoder: the chain of an action and, at each of its events, what happened there.

At every event of the chain (a relation that changes between two columns: seed 000's transition
T_ij ≠ 0, eq. (3)) the encoder takes the four descriptors of seed 000 §II-A.2:

- **d1** the two things whose relation changed, by role and, when observed, by object name;
- **d2** their relative pose at the event: where the second is in the first's frame, x, y, z [m] and the
  rotation vector [rad];
- **d3** the tool's movement since the previous event (the previous column), as the weights of a DMP
  (:mod:`secrun.sec.trajectory`);
- **d4** the force [N] and torque [N m] at the wrist at the event.

The result, :class:`Encoding`, is the pair (E, A) of seed 000: the chain and its action-encoder matrix,
written as the list of events with their descriptors (the matrix's non-zero cells).

From a run (:func:`encode`): the chain the run showed (an :class:`~secrun.sec.Observed`; from a trace,
:func:`secrun.sec.trace.observed_chain` over the role pairs, relabelled with the trace's bindings so that it
compares with action files) and its snapshots (poses, tool pose, wrench). From an action file
(:func:`encode_action`): there is no movement to read, so its descriptors are **d1 only**, by role; d2, d3
and d4 are None. Either way the encoding keeps what the chain asserts (:meth:`Sec.asserted`: dont_care rows
dropped, constant rows kept), the form the role-aware similarity compares.

This module is not imported by ``secrun.sec`` itself: it loads movement_primitives (and SciPy), which
``secrun lint`` has no need of.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any, NamedTuple

import numpy as np

from secrun.exceptions import ChainError, TraceFormatError
from secrun.sec.action import sec_of_action
from secrun.sec.chain import Sec
from secrun.sec.derivative import Event
from secrun.sec.observed import Observed
from secrun.sec.pair import Pair
from secrun.sec.trace import observed_chain, read_header, samples_of, trace_bindings, trace_records
from secrun.sec.trajectory import Trajectory, fit_trajectory, rotation_vectors
from secrun.spec import Action, load_action

Pose = tuple[float, ...]
"""x, y, z [m] and the orientation as a quaternion (w, x, y, z), as a trace writes poses."""


class Snapshot(NamedTuple):
    """The scene at one moment of a run: a trace's ``snapshot`` line (:func:`snapshots_of`).

    Attributes:
        time: [s].
        relations: every pair of scene objects and its relation, N, T or A.
        poses: each object's pose (:data:`Pose`).
        tool: the tool's working-point pose, or None.
        wrench: the wrist's force [N] and torque [N m], fx, fy, fz, tx, ty, tz, or None.
    """

    time: float
    relations: Mapping[Pair, str]
    poses: Mapping[str, Pose]
    tool: Pose | None = None
    wrench: tuple[float, ...] | None = None


def snapshots_of(records: Sequence[Mapping[str, Any]]) -> list[Snapshot]:
    """A trace's records (its header first, as :func:`secrun.sec.trace.trace_records` gives them) as the
    snapshots of the run: the relations of every two scene objects (:func:`secrun.sec.trace.samples_of`),
    the poses, the tool's pose and the wrench of each ``snapshot`` line."""
    lines = [r for r in records[1:] if r.get("event") == "snapshot"]
    snapshots = []
    for (time, relations), record in zip(samples_of(records), lines, strict=True):
        tool, wrench = record.get("tool"), record.get("wrench")
        snapshots.append(
            Snapshot(
                time,
                {Pair.parse(p): str(v) for p, v in relations.items()},
                {str(k): tuple(float(v) for v in p) for k, p in (record.get("poses") or {}).items()},
                tuple(float(v) for v in tool) if tool is not None else None,
                tuple(float(v) for v in wrench) if wrench is not None else None,
            )
        )
    return snapshots


@dataclass(frozen=True)
class Descriptors:
    """What happened at one event (seed 000's d1..d4); None where it is not known.

    Attributes:
        roles: d1, the event's two things by role (or by name, where no role is bound).
        objects: d1, the two scene objects by name, in the order of ``roles`` (None for an action file).
        pose: d2, the second's pose in the first's frame: x, y, z [m], rotation vector [rad].
        trajectory: d3, the tool's movement since the previous event.
        wrench: d4, the wrist's force [N] and torque [N m] at the event.
    """

    roles: tuple[str, str]
    objects: tuple[str, str] | None = None
    pose: tuple[float, ...] | None = None
    trajectory: Trajectory | None = None
    wrench: tuple[float, ...] | None = None


class Encoded(NamedTuple):
    """One event of a chain with its descriptors."""

    event: Event
    descriptors: Descriptors


@dataclass(frozen=True)
class Encoding:
    """An action as seed 000 stores it: its chain E and the descriptors at its events (A).

    Attributes:
        sec: what the chain asserts (:meth:`Sec.asserted`), the form the similarity compares.
        events: every event of ``sec``, column by column, with its descriptors.
        times: when each column of ``sec`` began [s] (None for an action file).
        source: what it was read from (a path), for the memory's records.
    """

    sec: Sec
    events: tuple[Encoded, ...]
    times: tuple[float, ...] | None = None
    source: str = ""

    @property
    def name(self) -> str:
        """The action's name (the chain's)."""
        return self.sec.name


def encode_action(action: Action | str | Path) -> Encoding:
    """An action file's encoding: what its chain asserts (:meth:`Sec.asserted`), and at each event d1
    alone, by role.

    Raises:
        SpecError: the file does not load, validate or lint.
    """
    source = "" if isinstance(action, Action) else str(action)
    loaded = action if isinstance(action, Action) else load_action(action)
    sec = sec_of_action(loaded).asserted()
    events = tuple(Encoded(e, Descriptors((e.pair.first, e.pair.second))) for e in sec.derivative().events)
    return Encoding(sec, events, None, source)


def _relative(first: Pose, second: Pose) -> tuple[float, ...]:
    """Where ``second`` is in ``first``'s frame: x, y, z [m], rotation vector [rad]."""
    a, b = np.asarray(first, dtype=float), np.asarray(second, dtype=float)
    if len(a) < 7 or len(b) < 7:  # no orientations: the offset in the world's axes
        return (*(float(v) for v in b[:3] - a[:3]), 0.0, 0.0, 0.0)
    w, v = a[3] / np.linalg.norm(a[3:7]), a[4:7] / np.linalg.norm(a[3:7])
    d = b[:3] - a[:3]
    # The offset turned by the first's inverse rotation (v -> -v).
    t = 2 * np.cross(-v, d)
    local = d + w * t + np.cross(-v, t)
    turn = rotation_vectors(np.stack([a[3:7], b[3:7]]))[1]
    return tuple(float(x) for x in (*local, *turn))


def _pose_of(snapshot: Snapshot, name: str, tool: str | None) -> Pose | None:
    if name in snapshot.poses:
        return snapshot.poses[name]
    return snapshot.tool if name == tool else None


def _trajectory(snapshots: Sequence[Snapshot], begin: float, end: float) -> Trajectory | None:
    """d3: the tool's movement from ``begin`` to ``end`` [s] (None with fewer than two poses in it)."""
    segment = [(s.time, s.tool) for s in snapshots if begin <= s.time <= end and s.tool is not None]
    if len({t for t, _ in segment}) < 2:
        return None
    return fit_trajectory([t for t, _ in segment], [p for _, p in segment])


def encode(
    observed: Observed,
    snapshots: Sequence[Snapshot],
    *,
    bindings: Mapping[str, str] | None = None,
    source: str = "",
) -> Encoding:
    """The encoding of a run: its observed chain, and the descriptors read from its snapshots.

    Args:
        observed: the chain the run showed and when each column began (:func:`secrun.sec.observe`, or
            :func:`secrun.sec.trace.observed_chain`), rows by object pairs or by role pairs.
        snapshots: the run's snapshots in time order (:func:`snapshots_of` reads them from a trace).
        bindings: role -> object (``{"tool": "knife", "obj1": "cucumber", ...}``): how d1 names the objects
            of role rows, and which object is the tool (whose pose a snapshot may give only as ``tool``).
        source: what the run was read from.

    Raises:
        ChainError: no snapshots.
    """
    if not snapshots:
        raise ChainError("a run's encoding needs its snapshots; there are none")
    sec = observed.sec.asserted()
    times = tuple(observed.times[j] for j in observed.sec.watched().kept_columns())
    when = np.array([s.time for s in snapshots])
    objects = {role: name for role, name in (bindings or {}).items() if name}
    tool = objects.get("tool")
    encoded = []
    for event in sec.derivative().events:
        at = snapshots[min(int(np.searchsorted(when, times[event.column])), len(snapshots) - 1)]
        names = (
            objects.get(event.pair.first, event.pair.first),
            objects.get(event.pair.second, event.pair.second),
        )
        first, second = (_pose_of(at, name, tool) for name in names)
        descriptors = Descriptors(
            (event.pair.first, event.pair.second),
            names,
            _relative(first, second) if first is not None and second is not None else None,
            _trajectory(snapshots, times[event.column - 1], times[event.column]),
            at.wrench,
        )
        encoded.append(Encoded(event, descriptors))
    return Encoding(sec, tuple(encoded), times, source)


def encode_trace(path: str | Path) -> Encoding:
    """The encoding of the run a trace records: its chain over the role pairs (as ``secrun compare`` reads
    it, :func:`secrun.sec.trace.observed_chain` with ``roles``) and the descriptors of its snapshots.

    Raises:
        TraceFormatError: not a trace of this version (``old-trace``, ``not-a-trace``), located.
        ChainError: a trace with no snapshots.
    """
    try:
        read_header(path)  # an empty file, or one that is no trace, is refused here, located
        records = list(trace_records(path))
        observed = observed_chain(path, roles=True, drop_static=False)
    except UnicodeDecodeError as err:
        raise TraceFormatError(
            path, 1, 1, "not-a-trace", f"not text ({err.reason}): not a JSONL trace"
        ) from err
    return encode(observed, snapshots_of(records), bindings=trace_bindings(path), source=str(path))


#: File suffixes read as action files; any other file is read as a trace.
ACTION_SUFFIXES = (".yaml", ".yml")


def encode_file(path: str | Path) -> Encoding:
    """The encoding of an action file (``.yaml``) or of a trace (any other file).

    Raises:
        SpecError: an action file that does not load; TraceFormatError: a file that is not a trace of this
            version; ChainError: a trace with no snapshots.
    """
    if Path(path).suffix.lower() in ACTION_SUFFIXES:
        return encode_action(path)
    return encode_trace(path)


__all__ = (
    "ACTION_SUFFIXES",
    "Descriptors",
    "Encoded",
    "Encoding",
    "Pose",
    "Snapshot",
    "encode",
    "encode_action",
    "encode_file",
    "encode_trace",
    "snapshots_of",
)
