"""Batches of randomised episodes: one action (or a task) in N seeded variants of its scene, across
processes.

:func:`plan_batch` checks the files and the faults once and makes the episodes' tasks (episode k runs the
scene's variant of seed S+k, :mod:`secrun.runs.episode`); :func:`run_batch` runs them on an engine
(:mod:`secrun.runs.engines`: local processes or a Dask scheduler) and gathers them into a :class:`Batch`,
whose summary is the batch table. The names of the episode and engine modules are importable from here too.
"""

from __future__ import annotations

import statistics
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from secrun.exceptions import SecrunError
from secrun.fsm import compile_action
from secrun.paths import default_scene_path
from secrun.runs.engines import (
    DASK_INSTALL,
    ENGINES,
    DaskEngine,
    Engine,
    EngineError,
    LocalEngine,
    make_engine,
)
from secrun.runs.episode import (
    ERROR,
    INCOMPLETE,
    SUCCESS,
    TASK,
    Episode,
    EpisodeTask,
    loaded,
    loaded_task_file,
    run_episode,
)
from secrun.runs.task import step_faults
from secrun.sim.faults import build_faults
from secrun.spec.library import file_kind
from secrun.spec.source import load_file

__all__ = (
    "DASK_INSTALL",
    "ENGINES",
    "ERROR",
    "INCOMPLETE",
    "SUCCESS",
    "Batch",
    "DaskEngine",
    "Engine",
    "EngineError",
    "Episode",
    "EpisodeTask",
    "LocalEngine",
    "make_engine",
    "plan_batch",
    "run_batch",
    "run_episode",
)


def plan_batch(
    action_path: str | Path,
    scene_path: str | Path | None = None,
    *,
    n: int,
    seed: int = 0,
    faults: Sequence[str] = (),
    retry: int | None = None,
    max_seed: int = 2**32 - 1,
    robot: str | None = None,
) -> list[EpisodeTask]:
    """The batch's episodes, once the action, the scene and the faults are found good (in this process,
    before any worker starts); ``action_path`` may be a task file (then no ``scene_path``: the task holds
    its scene, and each fault names its step, ``2/slip@S3``).

    Raises:
        SpecError: the action or the scene file is bad. FaultError: a fault that does not exist.
        SecrunError: the seeds S..S+n-1 go past ``max_seed``.
    """
    if seed + n - 1 > max_seed:
        raise SecrunError(
            f"--seed {seed} with --n {n} would run seeds up to {seed + n - 1}; the largest is {max_seed}"
        )
    # Absolute: a worker of a remote scheduler runs in a folder of its own.
    action_path = str(Path(action_path).resolve())
    if file_kind(action_path, load_file(action_path).data) == TASK:
        if scene_path is not None:
            raise SecrunError(f"{action_path}: a task holds its own scene; give no scene with it")
        task, actions = loaded_task_file(action_path, robot)
        # A fault that names no step, or does not exist in its step's action, is bad input found here.
        step_faults(task, faults, [compile_action(a) for a in actions])
        return [
            EpisodeTask(k, action_path, action_path, seed + k, tuple(faults), retry, robot, TASK)
            for k in range(n)
        ]
    scene = str(Path(scene_path if scene_path is not None else default_scene_path(action_path)).resolve())
    _, _, machine = loaded(action_path, scene, robot)
    build_faults(faults, machine)  # a misspelt fault is bad input, found before any worker starts
    return [EpisodeTask(k, action_path, scene, seed + k, tuple(faults), retry, robot) for k in range(n)]


@dataclass
class Batch:
    """A batch run: its episodes (in the order they finished) and what it took.

    Attributes:
        action: the action's file. scene: the scene file. seed: S, the first episode's seed.
        faults: the faults injected into every episode, as written. engine: its name. jobs: its workers.
        start_up: wall time to start the workers [s]. elapsed: wall time from the first episode given to
            the last one done [s].
    """

    action: str
    scene: str
    seed: int
    faults: tuple[str, ...]
    engine: str
    jobs: int
    episodes: list[Episode] = field(default_factory=list)
    start_up: float = 0.0
    elapsed: float = 0.0

    def counts(self) -> dict[str, int]:
        """Episodes by outcome: success first, then each other outcome, most frequent first."""
        counted: dict[str, int] = {SUCCESS: 0}
        for episode in self.episodes:
            counted[episode.outcome] = counted.get(episode.outcome, 0) + 1
        return {SUCCESS: counted.pop(SUCCESS)} | dict(sorted(counted.items(), key=lambda kv: (-kv[1], kv[0])))

    def summary(self) -> dict[str, Any]:
        """The figures of the batch table (``--json``'s ``summary``)."""
        n = len(self.episodes)
        ran = [e for e in self.episodes if e.outcome != ERROR]
        sim = sum(e.sim_time for e in ran)
        wall = sum(e.wall_time for e in ran)
        return {
            "action": Path(self.action).stem,
            "scene": self.scene,
            "seeds": [self.seed, self.seed + n - 1] if n else [],
            "faults": list(self.faults),
            "engine": self.engine,
            "jobs": self.jobs,
            "episodes": n,
            "outcomes": {
                outcome: {"count": count, "percent": round(100 * count / n, 1) if n else 0.0}
                for outcome, count in self.counts().items()
            },
            "median_sim_time": _rounded(statistics.median(e.sim_time for e in ran) if ran else None),
            "median_wall_time": _rounded(
                statistics.median(e.wall_time + e.setup_time for e in ran) if ran else None
            ),
            "real_time_factor": _rounded(sim / wall if wall > 0 else None),
            "episodes_per_second": _rounded(n / self.elapsed if self.elapsed > 0 else None),
            "start_up": _rounded(self.start_up),
            "elapsed": _rounded(self.elapsed),
        }

    def as_dict(self) -> dict[str, Any]:
        return {"summary": self.summary(), "episodes": [e.as_dict() for e in self.ordered()]}

    def ordered(self) -> list[Episode]:
        """The episodes by their index."""
        return sorted(self.episodes, key=lambda e: e.index)


def _rounded(value: float | None) -> float | None:
    """A figure of the summary to 4 decimals (0.1 ms of a time): enough to read, and no float noise."""
    return None if value is None else round(value, 4)


def run_batch(
    tasks: Sequence[EpisodeTask],
    engine: Engine,
    on_episode: Callable[[Episode], None] | None = None,
) -> Batch:
    """Runs ``tasks`` (:func:`plan_batch`) on ``engine``, calling ``on_episode`` as each one finishes.

    Raises:
        EngineError: the engine cannot be started.
    """
    first = tasks[0] if tasks else EpisodeTask(0, "", "", 0)
    began = time.perf_counter()
    with engine:
        batch = Batch(first.action, first.scene, first.seed, first.faults, engine.name, engine.jobs)
        batch.start_up = time.perf_counter() - began
        began = time.perf_counter()
        for episode in engine.episodes(tasks):
            batch.episodes.append(episode)
            if on_episode is not None:
                on_episode(episode)
        batch.elapsed = time.perf_counter() - began
    return batch
