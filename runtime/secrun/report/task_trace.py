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

from pathlib import Path

from secrun.fsm import Hook, Machine
from secrun.report.trace import RunLines, TraceFile
from secrun.runs.task import TaskResult
from secrun.sec.trace import SNAPSHOT_RATE, TRACE_FORMAT, TRACE_VERSION
from secrun.sim.task_scene import TaskWorld
from secrun.sim.task_state import TaskSceneReader
from secrun.sim.world import MujocoWorld
from secrun.spec import Role


class TaskTraceWriter(TraceFile):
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
            secrun.report.trace.TraceError: the file cannot be opened or written.
        """
        super().__init__(path)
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
        return [RunLines(self._out.write, world, self._reader, offset=self.now() - world.time, step=index)]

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
        )


__all__ = ("TaskTraceWriter",)
