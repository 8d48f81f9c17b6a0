"""Where a batch's episodes run: local processes (:class:`LocalEngine`, multiprocessing with ``spawn``) or
the workers of a Dask distributed scheduler (:class:`DaskEngine`, the optional extra ``secrun[dask]``), an
existing one or a ``LocalCluster`` started for the batch.

Each engine starts its workers on entering, before the clock of the batch starts
(:attr:`secrun.runs.batch.Batch.start_up`), so episodes per second are those of running workers.
"""

from __future__ import annotations

import contextlib
import logging
import multiprocessing
import signal
import warnings
from collections.abc import Iterator, Sequence
from concurrent.futures import Future, ProcessPoolExecutor, as_completed
from typing import Any, Protocol

from secrun.exceptions import SecrunError
from secrun.runs.episode import Episode, EpisodeTask, run_episode

__all__ = (
    "DASK_INSTALL",
    "ENGINES",
    "DaskEngine",
    "Engine",
    "EngineError",
    "LocalEngine",
    "make_engine",
)

#: The engines ``secrun batch --engine`` offers.
ENGINES = ("local", "dask")
#: How to get the Dask engine, as its error says.
DASK_INSTALL = "pip install 'secrun[dask]'"


class EngineError(SecrunError):
    """An engine cannot be had: its extra is not installed, or its scheduler cannot be reached."""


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
    import secrun.runs.action  # noqa: F401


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
    import secrun.runs.action  # noqa: F401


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
