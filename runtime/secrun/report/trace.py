"""JSONL traces of a run (docs/design.md §7; docs/trace.md): one JSON object per line, written to the OS
as each event happens. One writer, :class:`TraceWriter`, for a single action and for a task, whose trace is
this format with its steps one after another (docs/trace.md, "Tasks"; :meth:`TraceWriter.step_hooks`).

A trace cut off by a kill is valid up to its last line, because every line goes to the OS in one write
before the run goes on (nothing waits in a buffer). A write that fails (a full disk, an I/O error) takes
back what it wrote of its line, so the trace still ends on a whole line, and raises :class:`TraceError`.
Nothing wall-clock goes in, so the same seed gives a byte-identical trace.

Format ``secrun-trace``, version 2 (:data:`secrun.sec.trace.TRACE_VERSION`; schemas/trace.schema.json).
The first line is the header; then, in order, the run's events and its snapshots; the last line is a
``summary`` record::

    {"event": "header", "format": "secrun-trace", "version": 2, "action": "put_on",
     "scene": "actions/scenes/put_on.yaml", "seed": 7,
     "bindings": {"tool": "hand", "obj1": "cup", "obj2": "bucket", "place": "table"},
     "objects": ["hand", "cup", "bucket", "table"], "snapshot_rate": 20}
    {"event": "snapshot", "t": 0.04, "state": "S1", "poses": {"hand": [x, y, z, qw, qx, qy, qz], ...},
     "tool": [x, y, z, qw, qx, qy, qz], "wrench": [fx, fy, fz, tx, ty, tz],
     "touching": [["bucket", "table"], ["cup", "table"]], "absent": []}
    {"event": "transition", "t": 1.23, "state": "S2", "relations": "TTNNNT",
     "tool": [x, y, z, qw, qx, qy, qz], ...event data...}

The header names the scene file and seed (null: the nominal scene), binds each role to its object (null:
unbound) and lists every scene object, hand and table included (a held tool's hand too, as ``hand``).

A snapshot (:class:`secrun.sim.scene_state.SceneState`) is written before a tick whenever the relation of
any pair of objects changed since the last one, and once in every 1/``snapshot_rate`` s of sim time (on
the first tick at or after each multiple of 50 ms), and at the start and the end of the run. The relation
of a pair is A if either object is ``absent``, T if it is listed ``touching``, else N: touching as the
vision sensor decides it (:meth:`secrun.sim.sensing.Sensing.vision_touching`), whatever the action's
sensor for that row. ``wrench`` is the environment's force [N] and torque [Nm] on the hand, world frame,
about the wrist sensor, the gripper's weight removed. Positions are world [m], quaternions (w, x, y, z).

Each event line carries the sim time, the state, the debounced relation vector of the action's six rows
R1..R6 (letters, ``-`` unsettled) and the tool's working-point pose. The event data, by ``event``
(:class:`secrun.fsm.EventKind`): ``start`` the action's name, ``states`` and its chain (``columns``, one
six-letter string per state; ``types`` and ``sensors`` per row), so a trace can be read (``secrun plot``)
without the action file; ``relations`` the ``rows`` that changed; ``transition`` ``from``, ``to``,
``rows``; ``primitive_start`` / ``primitive_end`` the ``primitive`` and its ``index``; ``retry`` the
``attempt``; ``fault`` its ``phase`` (onset, clear, or not_made with the ``reason``, the trace's last line:
the run stopped there, or succeeded without it), ``name``, ``fault`` as written, ``params``, ``trigger``,
``target`` and ``onset`` time; ``failure`` the failure's kind, state, mismatches and sentence; ``end`` the
outcome. The closing ``summary`` adds the scene, the seed and the faults injected.

Every reader (:func:`read_trace`, :func:`secrun.report.trace_records.read_records`, ``secrun plot``,
:mod:`secrun.sec.trace`) refuses a file whose first line is not this header:
``TRACE:1:1: old-trace: ...`` (:class:`secrun.exceptions.TraceFormatError`).
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import TYPE_CHECKING, Any, Self

import numpy as np

from secrun.exceptions import SecrunError
from secrun.fsm import Event, EventKind, Execution, Hook, Machine
from secrun.report.jsonl import JsonLines
from secrun.sec.trace import SNAPSHOT_RATE, TRACE_FORMAT, TRACE_VERSION, trace_records
from secrun.sim.scene_state import SceneReader
from secrun.sim.world import MujocoWorld

if TYPE_CHECKING:
    from secrun.runs.task import TaskResult
    from secrun.sim.task_scene import TaskWorld
    from secrun.spec.task import Task

#: Decimals kept for times and poses: enough for 1 µs / 1 µm, short enough to read.
DECIMALS = 6


def _plain(value: Any) -> Any:
    """JSON-ready copy of event data: enums by value, numpy as lists, floats rounded."""
    if hasattr(value, "as_dict"):
        return _plain(value.as_dict())
    if isinstance(value, dict):
        return {str(_plain(k)): _plain(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_plain(v) for v in value]
    if isinstance(value, np.ndarray) and value.dtype.kind == "f" and value.ndim in (1, 2):
        # Straight to rounded floats, without recursing per number: a snapshot holds dozens of them.
        if value.ndim == 2:
            return [[round(v, DECIMALS) + 0.0 for v in row] for row in value.tolist()]
        return [round(v, DECIMALS) + 0.0 for v in value.tolist()]
    if isinstance(value, np.ndarray):
        return _plain(value.tolist())
    if isinstance(value, (np.floating, float)):
        return round(float(value), DECIMALS) + 0.0  # never -0.0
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


def _slot(time: float) -> int:
    """The 1/SNAPSHOT_RATE s of sim time that ``time`` [s] falls in (a rounding error short of it counts)."""
    return math.floor(time * SNAPSHOT_RATE + 1e-9)


class RunLines(Hook):
    """A hook for the executor that writes a run's events and snapshots, on a clock ``offset`` + the world's
    time: a single action's (offset 0) or one step of a task's (each event line also carrying ``step``);
    :class:`TraceWriter` is one, restarted for each step of a task.

    Args:
        write: writes one JSON-ready record as a whole line.
        world: the world the run happens in (its clock, the tool's pose).
        reader: reads the scene's relations and snapshots (``relations()``, ``read()``, ``names``).
        offset: sim time at which this world's clock started [s].
        step: the step's index in a task (None: no ``step`` field).
    """

    def __init__(
        self,
        write: Callable[[dict[str, Any]], None],
        world: MujocoWorld,
        reader: Any,
        *,
        offset: float = 0.0,
        step: int | None = None,
    ) -> None:
        self._write_line = write
        self._reader = reader
        self._restart(world, offset, step)

    def _restart(self, world: MujocoWorld, offset: float, step: int | None) -> None:
        """Writes the run in ``world`` from now on (a task's next step)."""
        self._world = world
        self._offset = offset
        self._step = {} if step is None else {"step": step}
        self._execution: Execution | None = None
        self._last: np.ndarray | None = None  # the relations of the last snapshot
        self._slot = -1  # the last 1/SNAPSHOT_RATE s of sim time a snapshot was written in
        self._snapped_at = -math.inf

    def _now(self) -> float:
        return self._offset + self._world.time

    # -- the run's lifecycle (secrun.fsm.Hook) ------------------------------------------------------------

    def on_start(self, execution: Execution) -> None:
        self._execution = execution

    def before_tick(self) -> None:
        """A snapshot when any pair's relation changed since the last one, or a new slot of sim time began."""
        relations = self._reader.relations()
        slot = _slot(self._now())
        if slot > self._slot or self._last is None or not np.array_equal(relations, self._last):
            self._snapshot(relations, slot)

    def on_event(self, event: Event) -> None:
        now = self._now()
        if event.kind is EventKind.END and now > self._snapped_at:
            self._snapshot(self._reader.relations(), _slot(now))  # the scene as the run ends
        pos, quat = self._world.tool_pose()
        record: dict[str, Any] = {
            "event": _plain(event.kind),
            "t": _plain(self._offset + event.time),
            **self._step,
            "state": _plain(event.state),
            "relations": relations_text(event.relations),
            "tool": _plain(np.concatenate((pos, quat))),
        }
        if event.data:
            record.update(_plain(event.data))
        self._write_line(record)

    def _snapshot(self, relations: np.ndarray, slot: int) -> None:
        scene = self._reader.read(relations)
        execution = self._execution
        now = self._now()
        # Built plain here (not through _plain's recursion): a snapshot is most of a trace's lines.
        self._write_line(
            {
                "event": "snapshot",
                "t": _plain(now),
                **self._step,
                "state": execution.machine.states[execution.state] if execution is not None else None,
                "poses": dict(zip(self._reader.names, _plain(scene.poses), strict=True)),
                "tool": _plain(scene.tool),
                "wrench": _plain(scene.wrench),
                "touching": [list(pair) for pair in scene.touching],
                "absent": list(scene.absent),
            }
        )
        self._last, self._slot, self._snapped_at = relations, slot, now


class TraceFile:
    """A trace file being written, one whole line per write (:class:`secrun.report.jsonl.JsonLines`).

    Use as a context manager, or call :meth:`close`.
    """

    def __init__(self, path: str | Path) -> None:
        """Opens (truncates) ``path``.

        Raises:
            TraceError: the file cannot be opened.
        """
        self.path = Path(path)
        self._out = JsonLines(self.path, trace_error(self.path))

    def write(self, record: dict[str, Any]) -> None:
        """Writes one whole line.

        Raises:
            TraceError: the write failed; the file is cut back to its last whole line.
        """
        self._out.write(_plain(record))

    @property
    def lines(self) -> int:
        """Lines written so far."""
        return self._out.lines

    def close(self) -> None:
        self._out.close()

    def __enter__(self) -> Self:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


class TraceWriter(TraceFile, RunLines):
    """The trace of a piece of work, a single action or a task: a hook for the executor that appends the
    header, each event and the snapshots to a JSONL file, one whole line per write.

    A single action's trace is written by this hook as it stands. A task's (docs/trace.md, "Tasks") names
    the task as its ``action``, binds no role (a task binds them per step), lists every task object (the
    hand and the table first) and carries ``task``: the task's name and each step's action and bindings;
    :meth:`step_hooks` (a ``run_task`` watcher) opens each step with a ``step`` line (``index``, ``action``,
    ``bindings``, ``t``), after which every event line carries ``step``, its index. Times run on from step to
    step: ``t`` is sim time since the first step began (a step's own ``time`` in its ``failure`` and ``end``
    data is since that step began).

    Use as a context manager, or call :meth:`close`; :meth:`summary` writes the closing record
    (:func:`run_summary`, :func:`task_summary`).
    """

    def __init__(
        self,
        path: str | Path,
        world: MujocoWorld | TaskWorld,
        *,
        scene: str | Path | None = None,
        seed: int | None = None,
    ) -> None:
        """Opens (truncates) ``path`` and writes the header.

        Args:
            path: the trace file; its folder must exist.
            world: the settled world the run happens in (poses, relations, wrench): a single action's, or a
                task's (:func:`secrun.sim.task_scene.build_task_world`, each step begun by
                :meth:`step_hooks`).
            scene: the scene file, or the task file, for the header (None: built in code).
            seed: the seed that drew the scene's variant (None: the nominal scene).

        Raises:
            TraceError: the file cannot be opened or written.
        """
        TraceFile.__init__(self, path)
        reader = SceneReader(world)
        single = isinstance(world, MujocoWorld)
        RunLines.__init__(self, self._out.write, world if single else None, reader)  # type: ignore[arg-type]
        self._data = world.data
        self._origin = float(world.data.time)
        header: dict[str, Any] = {
            "event": "header",
            "format": TRACE_FORMAT,
            "version": TRACE_VERSION,
            "action": "",
            "scene": str(scene) if scene is not None else None,
            "seed": seed,
            "bindings": reader.bindings,
            "objects": list(reader.names),
            "snapshot_rate": SNAPSHOT_RATE,
        }
        self._task: Task | None = None
        if isinstance(world, MujocoWorld):
            action = world.built.action
            header["action"] = action.name if action is not None else ""
        else:
            task = self._task = world.task
            header["action"] = task.name
            header["task"] = {
                "name": task.name,
                "steps": [
                    {"action": s.action, "bindings": {r.value: n for r, n in s.roles().items()}}
                    for s in task.steps
                ],
            }
        self.write(header)

    def now(self) -> float:
        """Sim time since the work's first step began [s]."""
        return float(self._data.time) - self._origin

    def step_hooks(self, index: int, world: MujocoWorld, machine: Machine) -> list[Hook]:
        """The hook that writes step ``index`` of a task: its ``step`` line now, then its events and the
        snapshots (a single action's one step has no ``step`` line: the writer is its hook as it stands)."""
        if self._task is None:
            return [self]
        self._reader.begin(world)
        bindings = {role.value: obj.name for role, obj in world.built.objects.items()}
        self.write(
            {"event": "step", "t": self.now(), "index": index, "action": machine.name, "bindings": bindings}
        )
        self._restart(world, self.now() - world.time, index)
        return [self]

    def summary(self, record: dict[str, Any]) -> None:
        """Writes the closing ``summary`` record."""
        self.write({"event": "summary", **record})


def trace_error(path: Path) -> Callable[[OSError], TraceError]:
    """What a failed write of the trace at ``path`` raises: one line naming the file and why."""
    return lambda err: TraceError(f"cannot write the trace {path}: {err.strerror or err}")


def run_summary(result: Any, scene: str | Path | None, seed: int | None) -> dict[str, Any]:
    """The closing ``summary`` record of a run (a ``secrun.runs.action.RunResult``): what ran, in which scene
    and seed, the faults injected (each with its onset and target) and the outcome."""
    return {
        "action": result.world.built.action.name,
        "scene": str(scene) if scene is not None else None,
        "seed": seed,
        "faults": [{"fault": f.label, "onset": f.onset, "target": f.target} for f in result.faults],
        **result.outcome.as_dict(),
    }


def task_summary(result: TaskResult, task_file: str | Path | None, seed: int | None) -> dict[str, Any]:
    """The closing ``summary`` record of a task: its outcome as a run's (the faults each with its ``step``),
    with ``steps``: each step's outcome, start and end."""
    failed = result.failed
    last = result.steps[-1] if result.steps else None
    return {
        "action": result.task.name,
        "scene": str(task_file) if task_file is not None else None,
        "seed": seed,
        "faults": [
            {"step": s.index, "fault": f.label, "onset": f.onset, "target": f.target}
            for s in result.steps
            for f in s.faults
        ],
        "success": result.success,
        "state": last.outcome.state if last else None,
        "failure": failed.outcome.failure.as_dict() if failed and failed.outcome.failure else None,
        "time": result.sim_time,
        "steps": [
            {
                "index": s.index,
                "action": s.action,
                "bindings": s.bindings,
                "success": s.success,
                "start": s.start,
                "end": s.end,
                "failure": s.outcome.failure.as_dict() if s.outcome.failure else None,
            }
            for s in result.steps
        ],
    }


def read_trace(path: str | Path) -> Iterator[dict[str, Any]]:
    """The records of a trace, in order, its header first; a last line cut off mid-write (a kill) is skipped.

    Raises:
        TraceFormatError: ``PATH:1:1: old-trace: ...``: the first line is no header of this version (an
            older secrun wrote it); ``not-a-trace``: a line that is not a JSON object with an ``event``.
    """
    return trace_records(path)
