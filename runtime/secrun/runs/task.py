"""Run a task: its steps one after another in one MuJoCo world, the roles bound anew for each step, as one
session (:mod:`secrun.runs.session`, the run of a single action too).

The world (:mod:`secrun.sim.task_scene`) is built once and settled once; then each step's machine runs in
a :class:`~secrun.sim.world.MujocoWorld` over that step's view of it, with the controller of the step
before: the objects stay where the previous step left them and the arm goes on from where it is. A step
that fails ends the task; the later steps do not run. This is the whole of ``secrun task`` below the
command line.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from secrun.exceptions import FaultError
from secrun.fsm import Listener, Machine, compile_action
from secrun.runs.session import Step, StepHooks, StepResult, run_steps
from secrun.sim.controller import Controller
from secrun.sim.faults import Fault, build_faults
from secrun.sim.task_scene import TaskWorld, build_task_world, settle_task_world, step_view
from secrun.sim.world import MujocoWorld
from secrun.spec import Action, load_action
from secrun.spec.inside_solid import task_problems
from secrun.spec.task import Task, load_task_file
from secrun.spec.task_lint import action_path


@dataclass(frozen=True)
class TaskResult:
    """A finished task.

    Attributes:
        task: the task's model. seed: the seed that drew the scene's variant, or None (nominal).
        steps: the steps that ran, in order (they stop at the first that failed).
        world: the task's one world. setup_time: wall seconds to build and settle it [s].
    """

    task: Task
    seed: int | None
    steps: tuple[StepResult, ...]
    world: TaskWorld
    setup_time: float

    @property
    def success(self) -> bool:
        """Every step ran and succeeded."""
        return len(self.steps) == len(self.task.steps) and all(s.success for s in self.steps)

    @property
    def failed(self) -> StepResult | None:
        """The step that failed, or None."""
        return next((s for s in self.steps if not s.success), None)

    @property
    def sim_time(self) -> float:
        """Sim time from the first step's start to the last one's end [s]."""
        return self.steps[-1].end if self.steps else 0.0

    @property
    def boundaries(self) -> list[tuple[float, float]]:
        """Each step's (start, end) in sim time since the task began [s]: the ground truth of a parse."""
        return [(s.start, s.end) for s in self.steps]


def step_actions_of(task: Task) -> list[Action]:
    """The action of every step, loaded and linted (a step names a shipped action or a file)."""
    where = task.source.path if task.source is not None else "."
    return [load_action(action_path(step.action, where)) for step in task.steps]


def prepare_task_world(
    task: Task, actions: Sequence[Action], rng: np.random.Generator | None = None
) -> tuple[TaskWorld, Controller]:
    """What :func:`run_task` does before any step runs: the world built (the variant ``rng`` draws, or the
    nominal one) and settled, and what the file fixes checked: every step's goal in reach, and every object
    where the scene puts it, at the first step that binds it. Where an object an earlier step bound is now
    is the run's doing: a move toward one taken out of reach fails that step (a primitive failure naming the
    target), exit 1. No step's position lies inside a solid where this variant's objects stand, or where
    the steps before it leave them, as far as that is known without physics (``inside-solid``).

    Raises:
        SpecError: located in the task file (the world cannot be built or come to rest; out of reach; a
            position inside a solid).
    """
    world = build_task_world(task, rng)
    inside = task_problems(task, actions, world.placements)
    if inside:
        raise inside[0]
    controller = settle_task_world(world)
    bound_before: set[str] = set()
    for index, (step, action) in enumerate(zip(task.steps, actions, strict=True)):
        names = step.roles()
        step_view(world, index, action, reach={r for r, name in names.items() if name not in bound_before})
        bound_before |= set(names.values())
    return world, controller


def step_faults(task: Task, faults: Sequence[str], machines: Sequence[Machine]) -> list[list[Fault]]:
    """Each step's faults, from faults written ``STEP/FAULT``: the step by its number (1-based) or by its
    action's name where only one step runs it, e.g. ``2/slip@S3:after=0.2``, ``put_on/knock@S2:role=obj2``.

    Raises:
        FaultError: a fault that names no step, a step the task has not, or a fault that does not exist in
            that step's action (the valid ones listed).
    """
    per_step: list[list[Fault]] = [[] for _ in task.steps]
    names = [step.action for step in task.steps]
    for text in faults:
        head, slash, fault = text.partition("/")
        head = head.strip()
        if not slash or not fault.strip():
            example = text.strip() or "slip@S3"
            raise FaultError(
                f"fault {text!r}: a task's fault names its step, STEP/FAULT, e.g. 2/{example} or "
                f"{names[0]}/{example} (steps: {_steps_text(names)})"
            )
        if head.isdigit():
            index = int(head) - 1
            if not 0 <= index < len(names):
                raise FaultError(f"fault {text!r}: the task has steps 1 to {len(names)}, not {head}")
        else:
            matches = [i for i, name in enumerate(names) if name == head]
            if len(matches) != 1:
                why = "no step runs" if not matches else f"steps {', '.join(str(i + 1) for i in matches)} run"
                raise FaultError(
                    f"fault {text!r}: {why} {head!r}; name the step by its number ({_steps_text(names)})"
                )
            index = matches[0]
        per_step[index] += build_faults([fault.strip()], machines[index])
    return per_step


def _steps_text(names: Sequence[str]) -> str:
    return ", ".join(f"{i + 1} {name}" for i, name in enumerate(names))


def run_task(
    task: Task,
    *,
    seed: int | None = None,
    actions: Sequence[Action] | None = None,
    faults: Sequence[str] = (),
    retry: int | None = None,
    listener: Listener | None = None,
    on_step: StepHooks | None = None,
    on_ready: Callable[[TaskWorld], StepHooks | None] | None = None,
    max_time: float | None = None,
) -> TaskResult:
    """Build the task's world (the variant ``seed`` draws, or the nominal one), settle it, and run its steps
    in order as one session (:mod:`secrun.runs.session`); a step that fails ends the task (a failure is a
    value, not an exception).

    Example::

        from secrun.spec.task import load_task_file
        from secrun.runs.task import run_task

        result = run_task(load_task_file("actions/tasks/tidy_table.yaml"), seed=3)
        result.success                       # every step succeeded
        result.boundaries                    # [(0.0, 8.6), (8.6, 17.0), ...] sim seconds, one per step
        [s.action for s in result.steps]     # ['put_on', 'take_down', 'push', ...]
        result.failed                        # None, or the StepResult that failed (its outcome.failure)

        run_task(task, faults=["2/slip@S3:after=0.2"])   # the second step's cup slips

    Args:
        task: the loaded task (:func:`secrun.spec.task.load_task_file`; lint it first with
            :func:`secrun.spec.task_lint.lint_task` to find a chain that cannot follow on).
        seed: draws the scene's randomised variant and seeds each step's run; None runs the nominal scene.
        actions: the action of each step (default: loaded from the steps' names).
        faults: faults to inject, each naming its step (:func:`step_faults`), checked before anything is
            built.
        retry: re-runs of a state after a postcondition failure, in every step (default: each action's).
        listener: gets every event of every step.
        on_step: called before each step runs; the hooks it returns watch that step.
        on_ready: called with the settled world before the first step; the step hooks it returns (a
            trace of the task, :meth:`secrun.report.trace.TraceWriter.step_hooks`) watch every
            step after ``on_step``'s.
        max_time: longest sim time of one step [s] (default: the per-state timeouts only).

    Returns:
        The steps that ran, each with its outcome and its start and end in sim time since the task began
        (the first step starts at 0, once the world has settled).

    Raises:
        SpecError: the task cannot be built, does not come to rest, or a step's goal or an object where the
            scene puts it is out of reach (located in the task file), before any step runs.
        FaultError: a fault that names no step of the task, or does not exist in its step's action.
        FaultNotMade: a fault its step cannot make (see :func:`secrun.runs.session.run_steps`).
    """
    actions = list(actions) if actions is not None else step_actions_of(task)
    machines = [compile_action(a) for a in actions]
    per_step = step_faults(task, faults, machines)
    began = time.perf_counter()
    world, controller = prepare_task_world(
        task, actions, np.random.default_rng(seed) if seed is not None else None
    )
    setup = time.perf_counter() - began
    watchers = [f for f in (on_step, on_ready(world) if on_ready is not None else None) if f is not None]
    base = 0 if seed is None else seed

    def step_world(index: int, action: Action) -> Callable[[], MujocoWorld]:
        def make() -> MujocoWorld:
            view = step_view(world, index, action, reach=())  # the goal again; the objects: above
            return MujocoWorld(view, seed=base + index, controller=controller)

        return make

    steps = [
        Step(machine, step_world(index, action), base + index, per_step[index], retry)
        for index, (action, machine) in enumerate(zip(actions, machines, strict=True))
    ]
    ran = run_steps(
        steps, watchers=watchers, listener=listener, max_time=max_time, origin=float(world.data.time)
    )
    return TaskResult(task, seed, tuple(ran), world, setup)


def run_task_file(path: str | Path, **kwargs: object) -> TaskResult:
    """:func:`run_task` of a task file, loaded with its checks."""
    return run_task(load_task_file(path), **kwargs)  # type: ignore[arg-type]


__all__ = (
    "StepHooks",
    "StepResult",
    "TaskResult",
    "run_task",
    "run_task_file",
    "step_actions_of",
    "step_faults",
)
