"""One episode of a batch: the task it runs and the plain record it leaves.

Episode k runs the scene's variant drawn by seed S+k, exactly as ``secrun ACTION --scene --seed S+k`` runs
it (:func:`secrun.runs.action.run_in_scene`), so any episode can be run again alone. Episodes travel as plain
records (:class:`EpisodeTask` in, :class:`Episode` out: outcome, failure, seed, timings), never live worlds,
so they run in any process (:mod:`secrun.runs.engines`).
"""

from __future__ import annotations

import functools
import time
from dataclasses import asdict, dataclass, field
from typing import Any

import numpy as np

from secrun.exceptions import SecrunError
from secrun.fsm import Machine, compile_action
from secrun.runs.action import run_in_scene
from secrun.spec import Action, check_action_file, load_scene_for
from secrun.spec.layout import draw
from secrun.spec.scene import Scene

__all__ = (
    "ERROR",
    "INCOMPLETE",
    "SUCCESS",
    "Episode",
    "EpisodeTask",
    "loaded",
    "run_episode",
)

#: An episode's outcome when the action reached its last state; otherwise the failure kind, or ERROR.
SUCCESS = "success"
#: The outcome of an episode whose scene variant could not be built or run (the sentence says why).
ERROR = "error"
#: The outcome of a run that stopped before its last state without a failure (no time left).
INCOMPLETE = "incomplete"


@dataclass(frozen=True)
class EpisodeTask:
    """What one episode runs (plain, picklable): the files, the seed, the faults as written."""

    index: int
    action: str
    scene: str
    seed: int
    faults: tuple[str, ...] = ()
    retry: int | None = None
    robot: str | None = None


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
        offsets: each randomised role's drawn (x, y) offset from its nominal pose [m].
        retries: how many times a state's outputs were re-run.
    """

    index: int
    seed: int
    outcome: str
    state: str
    sentence: str
    sim_time: float
    wall_time: float
    setup_time: float
    offsets: dict[str, tuple[float, float]] = field(default_factory=dict)
    retries: int = 0

    @property
    def success(self) -> bool:
        return self.outcome == SUCCESS

    def as_dict(self) -> dict[str, Any]:
        """The JSON form (one line of ``secrun batch --out``)."""
        record = asdict(self)
        record["offsets"] = {role: [round(v, 6) for v in xy] for role, xy in self.offsets.items()}
        for key in ("sim_time", "wall_time", "setup_time"):
            record[key] = round(record[key], 6)
        return record

    @staticmethod
    def from_dict(record: dict[str, Any]) -> Episode:
        offsets = {role: (float(x), float(y)) for role, (x, y) in record.get("offsets", {}).items()}
        return Episode(**{**record, "offsets": offsets})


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
    """Runs one episode (in any process); a scene variant that cannot be built is an ``error`` record."""
    action, scene, machine = loaded(task.action, task.scene, task.robot)
    offsets = _offsets(scene, task.seed)
    began = time.perf_counter()
    try:
        result = run_in_scene(
            action, scene, machine=machine, seed=task.seed, retry=task.retry, faults=task.faults
        )
    except SecrunError as err:
        wall = time.perf_counter() - began
        return Episode(task.index, task.seed, ERROR, "", " ".join(str(err).split()), 0.0, 0.0, wall, offsets)
    outcome = result.outcome
    failure = outcome.failure
    kind = SUCCESS if outcome.success else failure.kind.value if failure else INCOMPLETE
    return Episode(
        task.index,
        task.seed,
        kind,
        outcome.state,
        " ".join(failure.sentence.split()) if failure else "",
        result.sim_time,
        result.wall_time,
        result.setup_time,
        offsets,
        outcome.retries,
    )
