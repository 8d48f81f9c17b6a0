"""Batches of randomised episodes: one action in N seeded variants of its scene, across processes.

Episode k runs the scene's variant drawn by seed S+k, exactly as ``secrun ACTION --scene --seed S+k`` runs
it (:func:`secrun.sim.run.run_in_scene`), so any episode can be run again alone. Episodes travel as plain
records (:class:`Episode`: outcome, failure, seed, timings), never live worlds, so they run in any process:
local ones (:class:`LocalEngine`, multiprocessing with ``spawn``) or the workers of a Dask distributed
scheduler (:class:`DaskEngine`, the optional extra ``secrun[dask]``), an existing one or a
``LocalCluster`` started for the batch. Each engine starts its workers before the clock of the batch
starts (:attr:`Batch.start_up`), so episodes per second are those of running workers.
"""

from __future__ import annotations

import contextlib
import functools
import logging
import multiprocessing
import signal
import statistics
import time
import warnings
from collections.abc import Callable, Iterator, Sequence
from concurrent.futures import Future, ProcessPoolExecutor, as_completed
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any, Protocol

import numpy as np

from secrun.exceptions import SecrunError
from secrun.fsm import Machine, compile_action
from secrun.paths import default_scene_path
from secrun.sim.faults import build_faults
from secrun.sim.layout import draw
from secrun.sim.run import run_in_scene
from secrun.spec import Action, check_action_file, load_scene_for
from secrun.spec.scene import Scene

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

#: An episode's outcome when the action reached its last state; otherwise the failure kind, or ERROR.
SUCCESS = "success"
#: The outcome of an episode whose scene variant could not be built or run (the sentence says why).
ERROR = "error"
#: The outcome of a run that stopped before its last state without a failure (no time left).
INCOMPLETE = "incomplete"
#: The engines ``secrun batch --engine`` offers.
ENGINES = ("local", "dask")
#: How to get the Dask engine, as its error says.
DASK_INSTALL = "pip install 'secrun[dask]'"


class EngineError(SecrunError):
    """An engine cannot be had: its extra is not installed, or its scheduler cannot be reached."""


@dataclass(frozen=True)
class EpisodeTask:
    """What one episode runs (plain, picklable): the files, the seed, the faults as written."""

    index: int
    action: str
    scene: str
    seed: int
    faults: tuple[str, ...] = ()
    retry: int | None = None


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
def _loaded(action_path: str, scene_path: str) -> tuple[Action, Scene, Machine]:
    """The action, scene and machine of a batch, loaded once per process."""
    checked = check_action_file(action_path)
    scene = load_scene_for(scene_path, checked.action, checked.doc)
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
    action, scene, machine = _loaded(task.action, task.scene)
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


def plan_batch(
    action_path: str | Path,
    scene_path: str | Path | None = None,
    *,
    n: int,
    seed: int = 0,
    faults: Sequence[str] = (),
    retry: int | None = None,
    max_seed: int = 2**32 - 1,
) -> list[EpisodeTask]:
    """The batch's episodes, once the action, the scene and the faults are found good (in this process,
    before any worker starts).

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
    scene = str(Path(scene_path if scene_path is not None else default_scene_path(action_path)).resolve())
    _, _, machine = _loaded(action_path, scene)
    build_faults(faults, machine)  # a misspelt fault is bad input, found before any worker starts
    return [EpisodeTask(k, action_path, scene, seed + k, tuple(faults), retry) for k in range(n)]


class Engine(Protocol):
    """Where episodes run. Use as a context manager: entering starts the workers, leaving ends them."""

    name: str
    jobs: int

    def __enter__(self) -> Engine: ...

    def __exit__(self, *exc: object) -> None: ...

    def episodes(self, tasks: Sequence[EpisodeTask]) -> Iterator[Episode]:
        """Runs ``tasks`` and yields each episode as it finishes (in any order)."""
        ...


def _worker_start() -> None:
    """A local worker leaves Ctrl-C to the batch (the terminal sends it to the whole process group): the
    batch keeps what is done and ends the workers itself. The physics stack is imported now, before the
    batch's clock starts."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    import secrun.sim.run  # noqa: F401


def _ready() -> None:
    """A task that waits for nothing: run once per worker, it means the worker has started."""


class LocalEngine:
    """Episodes in ``jobs`` local processes (multiprocessing, ``spawn``); with one job, in this process."""

    name = "local"

    def __init__(self, jobs: int = 1) -> None:
        self.jobs = jobs
        self._pool: ProcessPoolExecutor | None = None

    def __enter__(self) -> LocalEngine:
        if self.jobs > 1:
            # spawn: a fresh interpreter per worker, whatever the caller's threads (MuJoCo is not fork-aware).
            self._pool = ProcessPoolExecutor(
                max_workers=self.jobs,
                mp_context=multiprocessing.get_context("spawn"),
                initializer=_worker_start,
            )
            for ready in [self._pool.submit(_ready) for _ in range(self.jobs)]:
                ready.result()
        return self

    def __exit__(self, *exc: object) -> None:
        if self._pool is not None:
            self._pool.shutdown(cancel_futures=True)
            self._pool = None

    def episodes(self, tasks: Sequence[EpisodeTask]) -> Iterator[Episode]:
        if self._pool is None:
            for task in tasks:
                yield run_episode(task)
            return
        futures: list[Future[Episode]] = [self._pool.submit(run_episode, task) for task in tasks]
        try:
            for future in as_completed(futures):
                yield future.result()
        finally:
            for future in futures:
                future.cancel()


class DaskEngine:
    """Episodes on a Dask distributed scheduler: the one at ``address``, or a ``LocalCluster`` of ``jobs``
    single-threaded worker processes started here (and ended on leaving)."""

    name = "dask"

    def __init__(self, jobs: int = 1, address: str | None = None) -> None:
        try:
            import distributed
        except ImportError as err:
            raise EngineError(f"--engine dask needs Dask distributed: {DASK_INSTALL}") from err
        self._distributed = distributed
        self.jobs = jobs
        self.address = address
        self._cluster: Any = None
        self._client: Any = None

    def __enter__(self) -> DaskEngine:
        distributed = self._distributed
        with _dask_quiet():
            if self.address is None:
                self._cluster = distributed.LocalCluster(
                    n_workers=self.jobs,
                    threads_per_worker=1,
                    processes=True,
                    dashboard_address=None,  # no web server (and no port taken) for a batch
                    silence_logs=logging.ERROR,
                )
                self._client = distributed.Client(self._cluster)
            else:
                try:
                    self._client = distributed.Client(self.address, timeout=10)
                except (OSError, TimeoutError) as err:
                    raise EngineError(
                        f"--address {self.address}: cannot reach a Dask scheduler: {err}"
                    ) from err
                self.jobs = max(1, sum(self._client.nthreads().values()))
            self._client.run(_worker_start_dask)
        return self

    def __exit__(self, *exc: object) -> None:
        with _dask_quiet():
            if self._client is not None:
                self._client.close()
            if self._cluster is not None:
                self._cluster.close()
        self._client = self._cluster = None

    def episodes(self, tasks: Sequence[EpisodeTask]) -> Iterator[Episode]:
        client = self._client
        assert client is not None, "use the engine as a context manager"
        # pure=False: every task runs (Dask would otherwise key two equal tasks as one).
        futures = client.map(run_episode, list(tasks), pure=False)
        try:
            for future in self._distributed.as_completed(futures):
                yield future.result()
        finally:
            client.cancel(futures)


def _worker_start_dask() -> None:
    """Imports the physics stack on a Dask worker, before the batch's clock starts."""
    import secrun.sim.run  # noqa: F401


@contextlib.contextmanager
def _dask_quiet() -> Iterator[None]:
    """Starting and closing a cluster, Dask warns of what a batch does not use (no dashboard, a worker
    closing while the scheduler ends): those warnings are not the user's concern."""
    with warnings.catch_warnings():
        warnings.filterwarnings("ignore", module=r"distributed(\.|$)")
        warnings.filterwarnings("ignore", category=ResourceWarning)
        yield


def make_engine(name: str, jobs: int, address: str | None = None) -> Engine:
    """The engine ``name`` (one of :data:`ENGINES`) of ``jobs`` workers.

    Raises:
        EngineError: an unknown name, an ``address`` for the local engine, or Dask not installed.
    """
    if name == "local":
        if address is not None:
            raise EngineError("--address is the Dask scheduler's: give it with --engine dask")
        return LocalEngine(jobs)
    if name == "dask":
        return DaskEngine(jobs, address)
    raise EngineError(f"no engine {name!r}; choose {', '.join(ENGINES)}")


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
