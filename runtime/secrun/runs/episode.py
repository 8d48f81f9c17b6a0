"""One episode of a batch: the work it runs and the plain record it leaves.

Episode k runs the scene's variant drawn by seed S+k, exactly as ``secrun ACTION --scene --seed S+k`` runs
it (:func:`secrun.runs.action.run_in_scene`), or a task's as ``secrun task TASK --seed S+k`` does
(:func:`secrun.runs.task.run_task`), so any episode can be run again alone. Episodes travel as plain
records (:class:`EpisodeTask` in, :class:`Episode` out: outcome, failure, seed, timings), never live worlds,
so they run in any process (:mod:`secrun.runs.engines`). A case of a fault suite is an episode too (its
fault's onset and the failure's rows in the record), so suites run on the same engines as batches.
"""

from __future__ import annotations

import functools
import time
from dataclasses import asdict, dataclass, field
from typing import Any

import numpy as np

from secrun.exceptions import FaultNotMade, SecrunError
from secrun.fsm import Machine, Outcome, compile_action
from secrun.runs.action import run_in_scene
from secrun.runs.task import run_task, step_actions_of
from secrun.spec import Action, check_action_file, load_scene_for
from secrun.spec.layout import draw, draw_task
from secrun.spec.scene import Scene
from secrun.spec.task import Task
from secrun.spec.task_lint import check_task_file

__all__ = (
    "ACTION",
    "ERROR",
    "TASK",
    "INCOMPLETE",
    "SUCCESS",
    "Episode",
    "EpisodeTask",
    "loaded",
    "loaded_task_file",
    "run_episode",
)

#: An episode's outcome when the action reached its last state; otherwise the failure kind, or ERROR.
SUCCESS = "success"
#: The outcome of an episode whose scene variant could not be built or run (the sentence says why).
ERROR = "error"
#: The outcome of a run that stopped before its last state without a failure (no time left).
INCOMPLETE = "incomplete"


#: What an episode runs: an action in its scene, or a task (its scene is in the task file).
ACTION, TASK = "action", "task"


@dataclass(frozen=True)
class EpisodeTask:
    """What one episode runs (plain, picklable): the files, the seed (None: the nominal scene), the faults
    as written (a task's each naming its step, ``2/slip@S3``).

    Attributes:
        kind: :data:`ACTION` (``action`` and ``scene`` are the files) or :data:`TASK` (``action`` is the task
            file, ``scene`` the same).
    """

    index: int
    action: str
    scene: str
    seed: int | None
    faults: tuple[str, ...] = ()
    retry: int | None = None
    robot: str | None = None
    kind: str = ACTION


@dataclass(frozen=True)
class Episode:
    """One finished episode, as a plain record.

    Attributes:
        index: k, the episode's place in the batch (0-based). seed: S+k, the scene variant's seed.
        outcome: :data:`SUCCESS`, the failure's kind (``constant_violation``, ...), or ``error``.
        state: the state the machine ended in ("" for an error).
        sentence: the failure's sentence ("" on success).
        sim_time: simulated time of the execution [s].
        wall_time: wall-clock time of the execution [s]. setup_time: of building and settling [s].
        offsets: each randomised role's (a task's: object's) drawn (x, y) offset from its nominal pose [m].
        retries: how many times a state's outputs were re-run.
        step: the 0-based step the episode ended in (0 for a single action).
        rows: the failure's relation rows, 0-based (empty on success).
        onset: when the first fault set in [s since the step began] (None: no fault, or it never came).
        not_made: why a fault could not be made (its onset told; the run stopped there), or "".
    """

    index: int
    seed: int | None
    outcome: str
    state: str
    sentence: str
    sim_time: float
    wall_time: float
    setup_time: float
    offsets: dict[str, tuple[float, float]] = field(default_factory=dict)
    retries: int = 0
    step: int = 0
    rows: tuple[int, ...] = ()
    onset: float | None = None
    not_made: str = ""

    @property
    def success(self) -> bool:
        return self.outcome == SUCCESS

    def as_dict(self) -> dict[str, Any]:
        """The JSON form (one line of ``secrun batch --out``)."""
        record = asdict(self)
        record["offsets"] = {role: [round(v, 6) for v in xy] for role, xy in self.offsets.items()}
        record["rows"] = list(self.rows)
        for key in ("sim_time", "wall_time", "setup_time"):
            record[key] = round(record[key], 6)
        return record

    @staticmethod
    def from_dict(record: dict[str, Any]) -> Episode:
        offsets = {role: (float(x), float(y)) for role, (x, y) in record.get("offsets", {}).items()}
        return Episode(**{**record, "offsets": offsets, "rows": tuple(record.get("rows", ()))})


@functools.lru_cache(maxsize=4)
def loaded(action_path: str, scene_path: str, robot: str | None = None) -> tuple[Action, Scene, Machine]:
    """The action, scene (run by ``robot``, None: its own) and machine of a batch, loaded once per
    process."""
    checked = check_action_file(action_path)
    scene = load_scene_for(scene_path, checked.action, checked.doc, robot)
    return checked.action, scene, compile_action(checked.action, source=action_path)


def _offsets(scene: Scene, seed: int) -> dict[str, tuple[float, float]]:
    """Each randomised role's (x, y) offset in the variant ``seed`` draws: the draw the run makes first."""
    nominal = draw(scene, None)
    drawn = draw(scene, np.random.default_rng(seed))
    return {
        role.value: (drawn[role].x - nominal[role].x, drawn[role].y - nominal[role].y)
        for role in drawn
        if (variation := scene.randomize.of(role.value)) is not None
        and (variation.x is not None or variation.y is not None)
    }


def run_episode(task: EpisodeTask) -> Episode:
    """Runs one episode (in any process); a scene variant that cannot be built is an ``error`` record, a
    fault its onset could not make a record saying why."""
    if task.kind == TASK:
        return _task_episode(task)
    action, scene, machine = loaded(task.action, task.scene, task.robot)
    offsets = _offsets(scene, task.seed) if task.seed is not None else {}
    began = time.perf_counter()
    try:
        result = run_in_scene(
            action, scene, machine=machine, seed=task.seed, retry=task.retry, faults=task.faults
        )
    except SecrunError as err:
        return _refused(task, err, time.perf_counter() - began, offsets)
    onsets = [f.onset for f in result.faults if f.onset is not None]
    return _record(
        task, result.outcome, result.sim_time, result.wall_time, result.setup_time, offsets, 0, onsets
    )


def _task_episode(task: EpisodeTask) -> Episode:
    loaded_task, actions = loaded_task_file(task.action, task.robot)
    offsets = _task_offsets(loaded_task, task.seed) if task.seed is not None else {}
    began = time.perf_counter()
    try:
        result = run_task(loaded_task, seed=task.seed, actions=actions, faults=task.faults, retry=task.retry)
    except SecrunError as err:
        return _refused(task, err, time.perf_counter() - began, offsets)
    last = result.steps[-1]
    onsets = [f.onset for step in result.steps for f in step.faults if f.onset is not None]
    wall = sum(s.wall_time for s in result.steps)
    return _record(task, last.outcome, result.sim_time, wall, result.setup_time, offsets, last.index, onsets)


def _refused(
    task: EpisodeTask, err: SecrunError, wall: float, offsets: dict[str, tuple[float, float]]
) -> Episode:
    """The record of an episode that raised: a fault not made where its onset told (the run stopped
    there), or a scene variant that cannot be built or run (``error``)."""
    if isinstance(err, FaultNotMade):
        return Episode(
            task.index,
            task.seed,
            ERROR,
            err.state or "",
            f"the fault could not be made: {err.reason}",
            err.time or 0.0,
            0.0,
            wall,
            offsets,
            not_made=err.reason,
        )
    return Episode(task.index, task.seed, ERROR, "", " ".join(str(err).split()), 0.0, 0.0, wall, offsets)


def _record(
    task: EpisodeTask,
    outcome: Outcome,
    sim_time: float,
    wall_time: float,
    setup_time: float,
    offsets: dict[str, tuple[float, float]],
    step: int,
    onsets: list[float],
) -> Episode:
    failure = outcome.failure
    kind = SUCCESS if outcome.success else failure.kind.value if failure else INCOMPLETE
    return Episode(
        task.index,
        task.seed,
        kind,
        outcome.state,
        " ".join(failure.sentence.split()) if failure else "",
        sim_time,
        wall_time,
        setup_time,
        offsets,
        outcome.retries,
        step,
        tuple(m.row for m in failure.mismatches) if failure else (),
        min(onsets) if onsets else None,
    )


@functools.lru_cache(maxsize=4)
def loaded_task_file(task_path: str, robot: str | None = None) -> tuple[Task, list[Action]]:
    """A batch's task (run by ``robot``, None: its own) and its steps' actions, loaded once per process."""
    task = check_task_file(task_path).run_by(robot)
    return task, step_actions_of(task)


def _task_offsets(task: Task, seed: int) -> dict[str, tuple[float, float]]:
    """Each randomised object's (x, y) offset in the variant ``seed`` draws: the draw the task's world makes
    first."""
    specs = {name: task.object_spec(name) for name in task.names()}
    nominal = draw_task(task, specs, None)
    drawn = draw_task(task, specs, np.random.default_rng(seed))
    return {
        name: (drawn[name].x - nominal[name].x, drawn[name].y - nominal[name].y)
        for name in drawn
        if (variation := task.scene.randomize.get(name)) is not None
        and (variation.x is not None or variation.y is not None)
    }
