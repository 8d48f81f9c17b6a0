"""Run one action in one scene: build (randomised by a seed), settle, execute as a session of one step
(:mod:`secrun.runs.session`), time it.

This is the whole of ``secrun ACTION.yaml --scene`` below the command line, so tests, benchmarks and batch
runs call exactly what the CLI calls.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from secrun.fsm import Hook, Listener, ListenerHook, Machine, Outcome, compile_action
from secrun.paths import default_scene_path
from secrun.runs.session import Step, run_steps
from secrun.sim.faults import Fault, FaultSpec, build_faults
from secrun.sim.scene import BuiltScene, build_scene
from secrun.sim.scene_checks import check_solid_positions
from secrun.sim.world import MujocoWorld
from secrun.spec import Action, load_action
from secrun.spec.scene import Scene, load_scene_file

__all__ = ("FaultLike", "RunResult", "default_scene_path", "prepare", "run_files", "run_in_scene")

#: A fault as ``run_in_scene`` takes it: written (``"knock@S3:role=obj2"``), parsed or built.
FaultLike = Fault | FaultSpec | str


@dataclass(frozen=True)
class RunResult:
    """One finished run.

    Attributes:
        outcome: the executor's outcome (success, or the failure with its diagnosis).
        world: the world it ran in (scene, controller, sensing), for inspection after the run.
        wall_time: wall-clock seconds of the execution (settling and building excluded) [s].
        setup_time: wall-clock seconds of building and settling the scene [s].
        seed: the seed that drew the scene's variant, or None for the nominal scene.
        faults: the faults injected, after the run (each with its onset time and target).
    """

    outcome: Outcome
    world: MujocoWorld
    wall_time: float
    setup_time: float
    seed: int | None
    faults: tuple[Fault, ...] = ()

    @property
    def sim_time(self) -> float:
        """Simulated time of the execution [s]."""
        return self.outcome.time

    @property
    def real_time_factor(self) -> float:
        """Simulated seconds per wall-clock second of the execution."""
        return self.sim_time / self.wall_time if self.wall_time > 0 else float("inf")


def prepare(action: Action, scene: Scene, seed: int | None = None) -> MujocoWorld:
    """Build the scene for ``action`` (the variant ``seed`` draws, or the nominal one), check that no
    position of the action lies inside a solid of it, and settle it.

    Raises:
        SpecError: the scene cannot serve the action (located in the scene file).
        SceneError: the scene does not compile or does not come to rest.
    """
    rng = np.random.default_rng(seed) if seed is not None else None
    built: BuiltScene = build_scene(scene, action, rng)
    check_solid_positions(built, randomised=rng is not None)
    return MujocoWorld(built, seed=0 if seed is None else seed)


def run_in_scene(
    action: Action,
    scene: Scene,
    *,
    machine: Machine | None = None,
    seed: int | None = None,
    retry: int | None = None,
    listener: Listener | None = None,
    hooks: Sequence[Hook] = (),
    faults: Sequence[FaultLike] = (),
    on_ready: Callable[[MujocoWorld], Listener | Hook | Sequence[Hook] | None] | None = None,
    max_time: float | None = None,
) -> RunResult:
    """Build, settle and execute ``action`` in ``scene``; a failed action is a value, not an exception.

    Args:
        action: the loaded action.
        scene: the loaded scene file.
        machine: the compiled action (default: compiled here).
        seed: draws the scene's randomised variant and seeds the run; None runs the nominal scene.
        retry: re-runs after a postcondition failure (default: the action's).
        listener: gets every event (live view, trace).
        hooks: lifecycle participants (viewers, recorders, your own faults), after the listener.
        faults: faults to inject (:mod:`secrun.sim.faults`), checked before the scene is built.
        on_ready: called with the settled world before the execution; the listener or hooks it returns
            (a trace writer that records the tool pose, a video recorder) get every event after ``listener``.
        max_time: longest simulated time of the execution [s] (default: the per-state timeouts only).

    Raises:
        SpecError, SceneError: the scene cannot serve the action.
        FaultError: a fault that does not exist.
        FaultNotMade: a fault this scene cannot make (before the run, so no trace is begun), or that the
            run could not make at its onset (the run ends there, its events so far delivered), or whose
            trigger never came although the run succeeded.
    """
    machine = machine if machine is not None else compile_action(action)
    built_faults = build_faults(faults, machine)  # a misspelt fault is found before any physics
    began = time.perf_counter()
    world = prepare(action, scene, seed)
    ready = time.perf_counter()

    def watch(index: int, settled: MujocoWorld, machine: Machine) -> list[Hook]:
        extra = on_ready(settled) if on_ready is not None else None
        first: list[Hook] = []
        if isinstance(extra, Sequence):
            first += extra
        elif extra is not None:
            first.append(extra if isinstance(extra, Hook) else ListenerHook(extra))
        return [*first, *hooks]

    step = Step(machine, lambda: world, 0 if seed is None else seed, built_faults, retry)
    # A fault not made at its onset raises out of the session; the world, built for this run, goes with it.
    (ran,) = run_steps([step], watchers=[watch], listener=listener, max_time=max_time)
    return RunResult(ran.outcome, world, ran.wall_time, ready - began, seed, ran.faults)


def run_files(
    action_path: str | Path,
    scene_path: str | Path | None = None,
    *,
    robot: str | None = None,
    **kwargs: object,
) -> RunResult:
    """:func:`run_in_scene` from files (the scene defaults to :func:`default_scene_path`), run by ``robot``
    (None: the robot the scene names)."""
    action = load_action(action_path)
    scene = load_scene_file(scene_path if scene_path is not None else default_scene_path(action_path))
    scene = scene.run_by(robot)
    machine = compile_action(action, source=action_path)
    return run_in_scene(action, scene, machine=machine, **kwargs)  # type: ignore[arg-type]
