"""Running an action's generated suite and measuring its failure detection (``secrun inject ACTION --all``).

Each detectable case runs once with ``retry`` 0 (detection is what is measured) and is judged against its
predicted diagnosis: **correct** when the failure's kind and state are the predicted ones and its relations
include the predicted row (or one of the rows the fault changes at the same moment); **wrong** when it
failed otherwise; **missed** when the run succeeded. Detection latency is the sim time from the fault's
onset to the failure. An undetectable case must run **clean** (any failure is a false **alarm**). A case
whose fault could not be made (no room for an obstacle where the mover is at onset; the run then stops
there, see :class:`~secrun.exceptions.FaultNotMade`) is **not made**, with the reason. Each transient
physical case (an obstacle or a stall that clears when the state is retried, an object nudged and still
within reach) runs again with ``retry``, and counts as **recovered** when the action then succeeds. (A
retry re-runs the outputs: for a sensor that missed a change that did happen, that can undo it, so sensor
faults are not retried.) Each case is an episode (:mod:`secrun.runs.episode`) run on an engine
(:mod:`secrun.runs.engines`), as a batch's are: in local processes (``jobs``) or on a Dask scheduler.
"""

from __future__ import annotations

import statistics
from collections.abc import Callable
from dataclasses import dataclass, field
from enum import Enum
from pathlib import Path
from typing import Any

from secrun.fsm import compile_file
from secrun.paths import default_scene_path
from secrun.runs.action import run_files
from secrun.runs.engines import Engine, LocalEngine
from secrun.runs.episode import ERROR, INCOMPLETE, SUCCESS, Episode, EpisodeTask, run_episode
from secrun.sim.faults.profile import Profile, ProfileRecorder
from secrun.sim.faults.suite import Case, Status, generate
from secrun.spec import load_action


@dataclass(frozen=True)
class Observed:
    """What one run of a case did (a plain record).

    Attributes:
        success: the action reached its final state. kind, state, rows: the failure's (None / empty on
        success). time: when the run ended or failed [s]. onset: when the fault began [s] (None: never).
        sentence: the failure's sentence. wall: wall-clock seconds of the run.
        not_made: why the fault could not be made (no room for an obstacle at its onset), or "".
    """

    success: bool
    kind: str | None
    state: str
    rows: tuple[int, ...]
    time: float
    onset: float | None
    sentence: str
    wall: float
    not_made: str = ""

    def as_dict(self) -> dict[str, Any]:
        return {
            "success": self.success,
            "kind": self.kind,
            "state": self.state,
            "rows": list(self.rows),
            "time": round(self.time, 4),
            "onset": None if self.onset is None else round(self.onset, 4),
            "sentence": self.sentence,
            "wall": round(self.wall, 3),
            "not_made": self.not_made,
        }

    @staticmethod
    def of(episode: Episode) -> Observed:
        """What the episode that ran a case did."""
        wall = episode.wall_time + episode.setup_time
        if episode.not_made:
            return Observed(
                False, None, episode.state, (), episode.sim_time, None, "", wall, episode.not_made
            )
        if episode.outcome == ERROR:
            return Observed(False, "error", "", (), 0.0, None, episode.sentence, wall)
        kind = None if episode.outcome in (SUCCESS, INCOMPLETE) else episode.outcome
        return Observed(
            episode.success,
            kind,
            episode.state,
            episode.rows,
            episode.sim_time,
            episode.onset,
            episode.sentence,
            wall,
        )


def case_episode(
    index: int,
    action_path: str,
    scene_path: str | None,
    seed: int | None,
    fault: str,
    retry: int = 0,
    robot: str | None = None,
) -> EpisodeTask:
    """The episode that runs ``fault`` (none: "") in the action's scene, by ``robot`` (None: its own)."""
    scene = str(scene_path if scene_path is not None else default_scene_path(action_path))
    return EpisodeTask(index, str(action_path), scene, seed, (fault,) if fault else (), retry, robot)


def run_case(
    action_path: str,
    scene_path: str | None,
    seed: int | None,
    fault: str,
    retry: int = 0,
    robot: str | None = None,
) -> Observed:
    """Runs ``fault`` in the action's scene (by ``robot``; None: its own), in this process, and says what
    happened (an error is a record too)."""
    return Observed.of(run_episode(case_episode(0, action_path, scene_path, seed, fault, retry, robot)))


class Verdict(str, Enum):
    """How a case's run compares with its prediction."""

    CORRECT = "correct"
    """Detected, with the predicted kind, state and relation."""
    WRONG = "wrong"
    """Detected, but attributed otherwise."""
    MISSED = "missed"
    """The run succeeded although the fault should have been detected."""
    NOT_MADE = "not_made"
    """The fault could not be made (no room for an obstacle at its onset, its trigger never came in a run
    that succeeded): the case tested nothing, and says why."""
    ERROR = "error"
    """The case could not be run: the fault or the scene raised an error (a defect to fix)."""
    CLEAN = "clean"
    """An undetectable case ran to success: no false alarm."""
    ALARM = "alarm"
    """An undetectable case failed: a false alarm."""


def judge(case: Case, observed: Observed) -> Verdict:
    """The verdict on one run of ``case``."""
    if observed.kind == "error":
        return Verdict.ERROR
    if observed.not_made:
        return Verdict.NOT_MADE
    if case.status is Status.UNDETECTABLE:
        return Verdict.CLEAN if observed.success else Verdict.ALARM
    if observed.onset is None:
        return Verdict.NOT_MADE  # the run failed before the fault's trigger came: it tested nothing
    if observed.success:
        return Verdict.MISSED
    expected = case.expected
    assert expected is not None
    right = observed.kind == expected.kind.value and observed.state == expected.state
    if expected.rows:
        right = right and any(row in observed.rows for row in expected.rows)
    return Verdict.CORRECT if right else Verdict.WRONG


@dataclass
class CaseResult:
    """A case, its run, its verdict and (for a transient case) whether a retry recovered it."""

    case: Case
    observed: Observed | None = None
    verdict: Verdict | None = None
    recovery: Observed | None = None

    @property
    def latency(self) -> float | None:
        o = self.observed
        if o is None or o.success or o.onset is None:
            return None
        return o.time - o.onset

    def as_dict(self) -> dict[str, Any]:
        return {
            **self.case.as_dict(),
            "observed": self.observed.as_dict() if self.observed else None,
            "verdict": self.verdict.value if self.verdict else None,
            "latency": None if self.latency is None else round(self.latency, 4),
            "recovered": None if self.recovery is None else self.recovery.success,
        }


@dataclass
class Coverage:
    """An action's suite, run: every case with its result, and the figures of the coverage table."""

    action: str
    scene: str
    seed: int | None
    nominal: Observed
    results: list[CaseResult] = field(default_factory=list)

    def _of(self, status: Status) -> list[CaseResult]:
        return [r for r in self.results if r.case.status is status]

    @property
    def detectable(self) -> list[CaseResult]:
        return self._of(Status.DETECTABLE)

    def count(self, *verdicts: Verdict) -> int:
        return sum(1 for r in self.results if r.verdict in verdicts)

    @property
    def latencies(self) -> list[float]:
        return [lat for r in self.detectable if (lat := r.latency) is not None]

    @property
    def recoveries(self) -> list[CaseResult]:
        return [r for r in self.results if r.recovery is not None]

    def summary(self) -> dict[str, Any]:
        latencies = self.latencies
        recoveries = self.recoveries
        return {
            "action": self.action,
            "cases": len(self.detectable),
            "detected": self.count(Verdict.CORRECT, Verdict.WRONG),
            "correct": self.count(Verdict.CORRECT),
            "wrong": self.count(Verdict.WRONG),
            "missed": self.count(Verdict.MISSED),
            "not_made": sum(1 for r in self.detectable if r.verdict is Verdict.NOT_MADE),
            "errors": self.count(Verdict.ERROR),
            "latency_median": statistics.median(latencies) if latencies else None,
            "latency_max": max(latencies) if latencies else None,
            "undetectable": len(self._of(Status.UNDETECTABLE)),
            "clean": self.count(Verdict.CLEAN),
            "alarms": self.count(Verdict.ALARM),
            "inapplicable": len(self._of(Status.INAPPLICABLE)),
            "recovery_cases": len(recoveries),
            "recovered": sum(1 for r in recoveries if r.recovery is not None and r.recovery.success),
        }

    @property
    def passed(self) -> bool:
        """Every detectable case that could be made correctly attributed, and no false alarm."""
        s = self.summary()
        return s["correct"] == s["cases"] - s["not_made"] and s["alarms"] == 0 and s["errors"] == 0

    def as_dict(self) -> dict[str, Any]:
        return {
            "action": self.action,
            "scene": self.scene,
            "seed": self.seed,
            "nominal": self.nominal.as_dict(),
            "summary": self.summary(),
            "cases": [r.as_dict() for r in self.results],
        }


#: Called after each run with (runs done, runs in all, what just ran).
Progress = Callable[[int, int, str], None]


def _runs(engine: Engine, work: list[EpisodeTask], progress: Progress | None) -> list[Observed]:
    """Runs the cases' episodes on ``engine``; what each did, in the order of ``work``."""
    observed: dict[int, Observed] = {}
    with engine:
        for episode in engine.episodes(work):
            observed[episode.index] = Observed.of(episode)
            if progress is not None:
                progress(
                    len(observed),
                    len(work),
                    work[episode.index].faults[0] if work[episode.index].faults else "",
                )
    return [observed[task.index] for task in work]


def profile(
    action_path: str | Path,
    scene_path: str | Path | None = None,
    seed: int | None = None,
    robot: str | None = None,
) -> Profile:
    """Runs the action once without faults (by ``robot``; None: the scene's own) and records its timing."""
    recorder = ProfileRecorder()
    result = run_files(action_path, scene_path, seed=seed, hooks=[recorder], robot=robot)
    return Profile.of_run(recorder, result.world, result.outcome)


def plan(
    action_path: str | Path,
    scene_path: str | Path | None = None,
    seed: int | None = None,
    robot: str | None = None,
) -> tuple[list[Case], Profile]:
    """The action's generated cases, timed from one nominal run (which must succeed)."""
    machine = compile_file(action_path)
    timing = profile(action_path, scene_path, seed, robot)
    return generate(machine, load_action(action_path), timing), timing


def run_suite(
    action_path: str | Path,
    scene_path: str | Path | None = None,
    *,
    seed: int | None = None,
    jobs: int = 1,
    recovery: bool = True,
    progress: Progress | None = None,
    robot: str | None = None,
    engine: Engine | None = None,
) -> Coverage:
    """Generates the action's suite and runs it (see the module docstring).

    Args:
        action_path: the action file. scene_path: its scene (default: the action's default scene).
        seed: the scene's randomised variant (None: the nominal scene).
        jobs: local processes to run cases in (when no ``engine`` is given). recovery: also run the
            transient cases with retries.
        progress: called after every run. robot: run by this robot (None: the one the scene names).
        engine: where the cases run (:mod:`secrun.runs.engines`, as a batch's episodes; default: ``jobs``
            local processes).
    """
    action_path = str(action_path)
    scene = str(scene_path if scene_path is not None else default_scene_path(action_path))
    cases, timing = plan(action_path, scene, seed, robot)
    outcome = timing.outcome
    failure = outcome.failure
    nominal = Observed(
        outcome.success,
        failure.kind.value if failure else None,
        outcome.state,
        tuple(m.row for m in failure.mismatches) if failure else (),
        outcome.time,
        None,
        failure.sentence if failure else "",
        0.0,
    )
    coverage = Coverage(load_action(action_path).name, scene, seed, nominal)
    runnable = [c for c in cases if c.status is not Status.INAPPLICABLE]
    retry = max(1, compile_file(action_path).retry)
    again = [c for c in runnable if recovery and c.recovery is not None]
    faults = [(c.fault, 0) for c in runnable] + [(c.recovery or "", retry) for c in again]
    work = [
        case_episode(k, action_path, scene, seed, fault, tries, robot)
        for k, (fault, tries) in enumerate(faults)
    ]
    engine = engine if engine is not None else LocalEngine(jobs)
    observed = _runs(engine, work, progress) if outcome.success else []
    by_case = dict(zip((id(c) for c in runnable), observed[: len(runnable)], strict=False))
    recovered = dict(zip((id(c) for c in again), observed[len(runnable) :], strict=False))
    for case in cases:
        seen = by_case.get(id(case))
        coverage.results.append(
            CaseResult(case, seen, judge(case, seen) if seen is not None else None, recovered.get(id(case)))
        )
    return coverage


__all__ = (
    "CaseResult",
    "Coverage",
    "Observed",
    "Progress",
    "Verdict",
    "case_episode",
    "judge",
    "plan",
    "profile",
    "run_case",
    "run_suite",
)
