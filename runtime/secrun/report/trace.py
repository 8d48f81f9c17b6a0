"""JSONL traces of a run (DESIGN.md §7): one JSON object per line, written to the OS as each event happens.

A trace cut off by a kill is valid up to its last line, because every line goes to the OS in one write
before the run goes on (nothing waits in a buffer). A write that fails (a full disk, an I/O error) takes
back what it wrote of its line, so the trace still ends on a whole line, and raises :class:`TraceError`.
Each event line carries the sim time, the state, the relation vector (six letters, R1..R6) and the tool's
working-point pose; the last line is a ``summary`` record. Nothing wall-clock goes in, so the same seed
gives a byte-identical trace.

Line format::

    {"event": "transition", "t": 1.23, "state": "S2", "relations": "TTNNNT",
     "tool": {"pos": [x, y, z], "quat": [w, x, y, z]}, ...event data...}

The event data, by ``event`` (:class:`secrun.fsm.EventKind`): ``start`` the action's name, ``states`` and its
chain (``columns``, one six-letter string per state; ``types`` and ``sensors`` per row), so a trace can be
read (``secrun plot``) without the action file; ``relations`` the ``rows`` that changed; ``transition``
``from``, ``to``, ``rows``; ``primitive_start`` / ``primitive_end`` the ``primitive`` and its ``index``;
``retry`` the ``attempt``; ``fault`` its ``phase`` (onset, clear or skipped), ``name``, ``fault`` as written,
``params``, ``trigger``, ``target`` and ``onset`` time; ``failure`` the failure's kind, state, mismatches
and sentence; ``end`` the outcome. The closing ``summary`` adds the scene, the seed and the faults injected.
"""

from __future__ import annotations

import contextlib
import errno
import json
import os
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import IO, Any

import numpy as np

from secrun.exceptions import SecrunError
from secrun.fsm import Event

#: Decimals kept for times and poses: enough for 1 µs / 1 µm, short enough to read.
DECIMALS = 6


#: Returns the tool's working-point pose now: position [m] and quaternion (w, x, y, z).
PoseSource = Callable[[], tuple[np.ndarray, np.ndarray]]


def _plain(value: Any) -> Any:
    """JSON-ready copy of event data: enums by value, numpy as lists, floats rounded."""
    if hasattr(value, "as_dict"):
        return _plain(value.as_dict())
    if isinstance(value, dict):
        return {str(_plain(k)): _plain(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_plain(v) for v in value]
    if isinstance(value, np.ndarray):
        return _plain(value.tolist())
    if isinstance(value, (np.floating, float)):
        return round(float(value), DECIMALS)
    if isinstance(value, np.integer):
        return int(value)
    if hasattr(value, "value") and isinstance(value.value, (str, int)):
        return value.value
    return value


def relations_text(relations: Any) -> str | None:
    """``TTNNNT``: the six relation values as one string, ``-`` for a row not settled yet."""
    if relations is None:
        return None
    return "".join("-" if r is None else getattr(r, "value", str(r)) for r in relations)


class TraceError(SecrunError):
    """The trace cannot be opened or written (its folder is missing, the disk is full, an I/O error)."""


class TraceWriter:
    """A listener for the executor that appends each event to a JSONL file, one whole line per write.

    Use as a context manager, or call :meth:`close`; :meth:`summary` writes the closing record.
    """

    def __init__(self, path: str | Path, pose: PoseSource | None = None) -> None:
        """Opens (truncates) ``path``.

        Args:
            path: the trace file; its folder must exist.
            pose: where the tool is now, for each event line; None leaves poses out.

        Raises:
            TraceError: the file cannot be opened for writing.
        """
        self.path = Path(path)
        try:
            # Unbuffered: each line is one write to the OS, so a kill never leaves half of it in a buffer.
            self._file: IO[bytes] = self.path.open("wb", buffering=0)
        except OSError as err:
            raise self._error(err) from err
        self._pose = pose
        self._size = 0
        self.lines = 0

    def _error(self, err: OSError) -> TraceError:
        return TraceError(f"cannot write the trace {self.path}: {err.strerror or err}")

    def write(self, record: dict[str, Any]) -> None:
        """Writes one whole line.

        Raises:
            TraceError: the write failed; the file is cut back to its last whole line.
        """
        line = (json.dumps(_plain(record), separators=(",", ":")) + "\n").encode("utf-8")
        written = 0
        try:
            while written < len(line):
                count = self._file.write(line[written:])
                if not count:  # a file that takes nothing more would loop here forever
                    raise OSError(errno.EIO, os.strerror(errno.EIO))
                written += count
        except OSError as err:
            with contextlib.suppress(OSError):  # a device or a pipe cannot be cut back; a file can
                self._file.truncate(self._size)
            raise self._error(err) from err
        self._size += len(line)
        self.lines += 1

    def __call__(self, event: Event) -> None:
        record: dict[str, Any] = {
            "event": _plain(event.kind),
            "t": event.time,
            "state": _plain(event.state),
            "relations": relations_text(event.relations),
        }
        if self._pose is not None:
            pos, quat = self._pose()
            record["tool"] = {"pos": pos, "quat": quat}
        if event.data:
            record.update(_plain(event.data))
        self.write(record)

    def summary(self, record: dict[str, Any]) -> None:
        """Writes the closing ``summary`` record."""
        self.write({"event": "summary", **record})

    def close(self) -> None:
        if not self._file.closed:
            self._file.close()

    def __enter__(self) -> TraceWriter:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


def run_summary(result: Any, scene: str | Path | None, seed: int | None) -> dict[str, Any]:
    """The closing ``summary`` record of a run (a ``secrun.sim.run.RunResult``): what ran, in which scene
    and seed, the faults injected (each with its onset and target) and the outcome."""
    return {
        "action": result.world.built.action.name,
        "scene": str(scene) if scene is not None else None,
        "seed": seed,
        "faults": [{"fault": f.label, "onset": f.onset, "target": f.target} for f in result.faults],
        **result.outcome.as_dict(),
    }


def read_trace(path: str | Path) -> Iterator[dict[str, Any]]:
    """The records of a trace, in order; a last line cut off mid-write (a kill) is skipped."""
    with Path(path).open(encoding="utf-8") as file:
        for line in file:
            if not line.endswith("\n"):
                return
            yield json.loads(line)
