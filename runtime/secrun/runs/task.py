"""Run a task: its steps one after another in one MuJoCo world, the roles bound anew for each step.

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

from secrun.fsm import Hook, Machine, Outcome, compile_action, execute
from secrun.sim.controller import Controller
from secrun.sim.task_scene import TaskWorld, build_task_world, settle_task_world, step_view
from secrun.sim.world import MujocoWorld
from secrun.spec import Action, load_action
from secrun.spec.inside_solid import task_problems
from secrun.spec.task import Task, load_task_file
from secrun.spec.task_lint import action_path

#: Called as each step is about to run, with its index, its world and its machine; returns the hooks that
#: watch it (a live view, the task's trace).
StepHooks = Callable[[int, MujocoWorld, Machine], Sequence[Hook]]


@dataclass(frozen=True)
class StepResult:
    """One step that ran.

    Attributes:
        index: the step's 0-based index in the task. action: the action's name.
        bindings: role -> object name, for the roles the action uses.
        outcome: the executor's outcome (its times are since the step began).
        start, end: sim time of the step's start and end since the task's first step began [s].
        wall_time: wall-clock seconds of the step's execution [s].
        world: the step's world (its sensing and primitives), for inspection after the run.
    """

    index: int
    action: str
    bindings: dict[str, str]
    outcome: Outcome
    start: float
    end: float
    wall_time: float
    world: MujocoWorld

    @property
    def success(self) -> bool:
        return self.outcome.success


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


def run_task(
    task: Task,
    *,
    seed: int | None = None,
    actions: Sequence[Action] | None = None,
    on_step: StepHooks | None = None,
    on_ready: Callable[[TaskWorld], StepHooks | None] | None = None,
    max_time: float | None = None,
) -> TaskResult:
    """Build the task's world (the variant ``seed`` draws, or the nominal one), settle it, and run its steps
    in order; a step that fails ends the task (a failure is a value, not an exception).

    Example::

        from secrun.spec.task import load_task_file
        from secrun.runs.task import run_task

        result = run_task(load_task_file("actions/tasks/tidy_table.yaml"), seed=3)
        result.success                       # every step succeeded
        result.boundaries                    # [(0.0, 8.6), (8.6, 17.0), ...] sim seconds, one per step
        [s.action for s in result.steps]     # ['put_on', 'take_down', 'push', ...]
        result.failed                        # None, or the StepResult that failed (its outcome.failure)

    Args:
        task: the loaded task (:func:`secrun.spec.task.load_task_file`; lint it first with
            :func:`secrun.spec.task_lint.lint_task` to find a chain that cannot follow on).
        seed: draws the scene's randomised variant and seeds each step's run; None runs the nominal scene.
        actions: the action of each step (default: loaded from the steps' names).
        on_step: called before each step runs; the hooks it returns watch that step.
        on_ready: called with the settled world before the first step; the step hooks it returns (a
            trace of the task, :meth:`secrun.report.task_trace.TaskTraceWriter.step_hooks`) watch every
            step after ``on_step``'s.
        max_time: longest sim time of one step [s] (default: the per-state timeouts only).

    Returns:
        The steps that ran, each with its outcome and its start and end in sim time since the task began
        (the first step starts at 0, once the world has settled).

    Raises:
        SpecError: the task cannot be built, does not come to rest, or a step's goal or an object where the
            scene puts it is out of reach (located in the task file), before any step runs.
    """
    actions = list(actions) if actions is not None else step_actions_of(task)
    machines = [compile_action(a) for a in actions]
    began = time.perf_counter()
    world, controller = prepare_task_world(
        task, actions, np.random.default_rng(seed) if seed is not None else None
    )
    setup = time.perf_counter() - began
    watchers = [f for f in (on_step, on_ready(world) if on_ready is not None else None) if f is not None]
    origin = float(world.data.time)
    steps: list[StepResult] = []
    for index, (action, machine) in enumerate(zip(actions, machines, strict=True)):
        view = step_view(world, index, action, reach=())  # the goal again; the objects: above
        step_world = MujocoWorld(view, seed=(0 if seed is None else seed) + index, controller=controller)
        hooks = [hook for watch in watchers for hook in watch(index, step_world, machine)]
        start = float(world.data.time) - origin
        ran = time.perf_counter()
        outcome = execute(machine, step_world, hooks=hooks, max_time=max_time)
        bindings = {role.value: obj.name for role, obj in view.objects.items()}
        steps.append(
            StepResult(
                index,
                action.name,
                bindings,
                outcome,
                start,
                float(world.data.time) - origin,
                time.perf_counter() - ran,
                step_world,
            )
        )
        if not outcome.success:
            break
    return TaskResult(task, seed, tuple(steps), world, setup)


def run_task_file(path: str | Path, **kwargs: object) -> TaskResult:
    """:func:`run_task` of a task file, loaded with its checks."""
    return run_task(load_task_file(path), **kwargs)  # type: ignore[arg-type]


__all__ = ("StepHooks", "StepResult", "TaskResult", "run_task", "run_task_file", "step_actions_of")
