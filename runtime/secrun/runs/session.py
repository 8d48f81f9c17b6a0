"""The one run of every kind of work: steps one after another in one settled world.

A single action is a session of one step (:func:`secrun.runs.action.run_in_scene`), a task a session of its
steps (:func:`secrun.runs.task.run_task`); both go through :func:`run_steps`, so what a step gets is the same
whatever ran it: its world (the roles bound to the scene's objects for this step, the controller of the
step before), its faults bound to that world (a fault the world cannot make is refused before the step's
hooks begin), the hooks that watch it (a live view, a trace, a video, a viewer, in the order given, then
the faults), its retries and its longest time, and at its end the check that every fault was made. A step
that fails ends the session; the later steps do not run.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass

from secrun.fsm import Hook, Listener, Machine, Outcome, execute
from secrun.sim.faults import Fault, check_made, inject
from secrun.sim.world import MujocoWorld

__all__ = ("Step", "StepHooks", "StepResult", "run_steps")

#: Called as each step is about to run, with its index, its world and its machine; returns the hooks that
#: watch it (a live view, a trace, a video).
StepHooks = Callable[[int, MujocoWorld, Machine], Sequence[Hook]]


@dataclass(frozen=True)
class Step:
    """One step to run.

    Attributes:
        machine: the step's compiled action.
        world: makes the step's world once the steps before it have run (it reads where they left the
            objects and the hand). seed: seeds the step's faults (each its own generator).
        faults: the faults to inject into this step, built (:func:`secrun.sim.faults.build_faults`).
        retry: re-runs after a postcondition failure (None: the action's own).
    """

    machine: Machine
    world: Callable[[], MujocoWorld]
    seed: int = 0
    faults: Sequence[Fault] = ()
    retry: int | None = None


@dataclass(frozen=True)
class StepResult:
    """One step that ran.

    Attributes:
        index: the step's 0-based index. action: the action's name.
        bindings: role -> object name, for the roles the action uses.
        outcome: the executor's outcome (its times are since the step began).
        start, end: sim time of the step's start and end since the session's first step began [s].
        wall_time: wall-clock seconds of the step's execution [s].
        world: the step's world (its sensing and primitives), for inspection after the run.
        faults: the faults injected into the step, after it (each with its onset time and target).
    """

    index: int
    action: str
    bindings: dict[str, str]
    outcome: Outcome
    start: float
    end: float
    wall_time: float
    world: MujocoWorld
    faults: tuple[Fault, ...] = ()

    @property
    def success(self) -> bool:
        return self.outcome.success


def run_steps(
    steps: Sequence[Step],
    *,
    watchers: Sequence[StepHooks] = (),
    listener: Listener | None = None,
    max_time: float | None = None,
    origin: float | None = None,
) -> list[StepResult]:
    """Runs ``steps`` in order until one fails; a failed step is a value, not an exception.

    Args:
        steps: the steps, each making its world when its turn comes.
        watchers: called as each step starts; the hooks they return watch it, in order.
        listener: gets every event of every step, before the hooks.
        max_time: longest simulated time of one step [s] (default: the per-state timeouts only).
        origin: sim time the session's clock starts at [s] (default: the first step's start).

    Raises:
        FaultNotMade: a fault its step cannot make (before the step's hooks begin), could not make at its
            onset (the step ends there, its events so far delivered), or whose trigger never came in a
            step that succeeded.
    """
    results: list[StepResult] = []
    for index, step in enumerate(steps):
        world = step.world()
        if origin is None:
            origin = float(world.data.time)
        # Bound before the watchers: a fault the world cannot make is refused before a trace or video begins.
        run_world, bound = inject(world, step.faults, step.machine, seed=step.seed)
        hooks = [hook for watch in watchers for hook in watch(index, world, step.machine)]
        start = float(world.data.time) - origin
        began = time.perf_counter()
        outcome = execute(
            step.machine,
            run_world,
            listener=listener,
            hooks=[*hooks, *bound],
            retry=step.retry,
            max_time=max_time,
        )
        check_made(bound)
        bindings = {role.value: obj.name for role, obj in world.built.objects.items()}
        end = float(world.data.time) - origin
        wall = time.perf_counter() - began
        results.append(
            StepResult(index, step.machine.name, bindings, outcome, start, end, wall, world, bound)
        )
        if not outcome.success:
            break
    return results
