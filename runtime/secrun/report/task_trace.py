"""The one JSONL trace of a whole task (docs/trace.md, "Tasks"): the format of a single action's trace, its
steps one after another, and snapshots over every pair of the task's objects.

The header names the task as its ``action``, binds no role (a task binds them per step), lists every task
object (the hand and the table first) and carries ``task``: the task's name and each step's action and
bindings. Each step opens with a ``step`` line (``index``, ``action``, ``bindings``, ``t``); every event
line after it carries ``step``, its index. Times run on from step to step: ``t`` is sim time since the
first step began (a step's own ``time`` in its ``failure`` and ``end`` data is since that step began). The
closing ``summary`` is the task's outcome with ``steps``: each step's outcome, start and end.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import numpy as np

from secrun.fsm import Event, EventKind, Execution, Hook, Machine
from secrun.report.jsonl import JsonLines
from secrun.report.trace import TraceError, _plain, _slot, relations_text
from secrun.sec.trace import SNAPSHOT_RATE, TRACE_FORMAT, TRACE_VERSION
from secrun.sim.task import TaskResult
from secrun.sim.task_scene import TaskWorld
from secrun.sim.task_state import TaskSceneReader
from secrun.sim.world import MujocoWorld
from secrun.spec import Role


class TaskTraceWriter:
    """Writes a task's trace: the header now, then, through :meth:`step_hooks`, each step's lines.

    Use as a context manager, or call :meth:`close`; :meth:`summary` writes the closing record.
    """

    def __init__(
        self,
        path: str | Path,
        world: TaskWorld,
        *,
        task_file: str | Path | None = None,
        seed: int | None = None,
    ) -> None:
        """Opens (truncates) ``path`` and writes the header.

        Args:
            path: the trace file; its folder must exist.
            world: the task's world, built and settled (:func:`secrun.sim.task_scene.build_task_world`).
            task_file: the task file, for the header (None: built in code).
            seed: the seed that drew the scene's variant (None: the nominal scene).

        Raises:
            TraceError: the file cannot be opened or written.
        """
        self.path = Path(path)
        self._out = JsonLines(self.path, self._error)
        self._reader = TaskSceneReader(world)
        self._origin = float(world.data.time)
        self._task_file = str(task_file) if task_file is not None else None
        self._seed = seed
        task = world.task
        self.write(
            {
                "event": "header",
                "format": TRACE_FORMAT,
                "version": TRACE_VERSION,
                "action": task.name,
                "scene": self._task_file,
                "seed": seed,
                "bindings": {role.value: None for role in Role},
                "objects": list(self._reader.names),
                "snapshot_rate": SNAPSHOT_RATE,
                "task": {
                    "name": task.name,
                    "steps": [
                        {"action": s.action, "bindings": {r.value: n for r, n in s.roles().items()}}
                        for s in task.steps
                    ],
                },
            }
        )

    def _error(self, err: OSError) -> TraceError:
        return TraceError(f"cannot write the trace {self.path}: {err.strerror or err}")

    def write(self, record: dict[str, Any]) -> None:
        """Writes one whole line.

        Raises:
            TraceError: the write failed; the file is cut back to its last whole line.
        """
        self._out.write(_plain(record))

    def now(self) -> float:
        """Sim time since the task's first step began [s]."""
        return float(self._reader.world.data.time) - self._origin

    def step_hooks(self, index: int, world: MujocoWorld, machine: Machine) -> list[Hook]:
        """The hook that writes step ``index``: its ``step`` line now, then its events and the snapshots."""
        self._reader.begin(world)
        bindings = {role.value: obj.name for role, obj in world.built.objects.items()}
        self.write(
            {"event": "step", "t": self.now(), "index": index, "action": machine.name, "bindings": bindings}
        )
        return [_StepTrace(self, index, world)]

    def summary(self, result: TaskResult) -> None:
        """Writes the closing ``summary`` record: the task's outcome and each step's."""
        failed = result.failed
        last = result.steps[-1] if result.steps else None
        self.write(
            {
                "event": "summary",
                "action": result.task.name,
                "scene": self._task_file,
                "seed": self._seed,
                "faults": [],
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
        )

    def close(self) -> None:
        self._out.close()

    def __enter__(self) -> TaskTraceWriter:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


class _StepTrace(Hook):
    """One step's events and snapshots, on the task's clock."""

    def __init__(self, trace: TaskTraceWriter, index: int, world: MujocoWorld) -> None:
        self._trace = trace
        self._index = index
        self._world = world
        self._reader = trace._reader
        self._execution: Execution | None = None
        self._last: np.ndarray | None = None
        self._slot = -1
        self._snapped_at = -math.inf

    def on_start(self, execution: Execution) -> None:
        self._execution = execution

    def before_tick(self) -> None:
        """A snapshot when any pair's relation changed since the last one, or a new slot of sim time began."""
        relations = self._reader.relations()
        slot = _slot(self._trace.now())
        if slot > self._slot or self._last is None or not np.array_equal(relations, self._last):
            self._snapshot(relations, slot)

    def on_event(self, event: Event) -> None:
        now = self._trace.now()
        if event.kind is EventKind.END and now > self._snapped_at:
            self._snapshot(self._reader.relations(), _slot(now))  # the world as the step ends
        pos, quat = self._world.tool_pose()
        record: dict[str, Any] = {
            "event": _plain(event.kind),
            "t": now - self._world.time + event.time,
            "step": self._index,
            "state": _plain(event.state),
            "relations": relations_text(event.relations),
            "tool": np.concatenate((pos, quat)),
        }
        if event.data:
            record.update(_plain(event.data))
        self._trace.write(record)

    def _snapshot(self, relations: np.ndarray, slot: int) -> None:
        scene = self._reader.read(relations)
        execution = self._execution
        now = self._trace.now()
        self._trace.write(
            {
                "event": "snapshot",
                "t": now,
                "step": self._index,
                "state": execution.machine.states[execution.state] if execution is not None else None,
                "poses": dict(zip(self._reader.names, _plain(scene.poses), strict=True)),
                "tool": scene.tool,
                "wrench": scene.wrench,
                "touching": [list(pair) for pair in scene.touching],
                "absent": list(scene.absent),
            }
        )
        self._last, self._slot, self._snapped_at = relations, slot, now


__all__ = ("TaskTraceWriter",)
