"""Running an action in MuJoCo from a test, with faults, keeping its trace: :func:`run_action`.

The action is a shipped name or a path from the test file's folder (:mod:`secrun.testing.locate`). MuJoCo
and the rest of the physics stack are imported when an action is run, not when this module is: a test of
the machine alone (a :class:`~secrun.testing.ScriptedWorld`) never loads them.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any

from secrun.exceptions import SecrunError
from secrun.fsm import Failure, Outcome
from secrun.testing.locate import find_action, find_scene

if TYPE_CHECKING:
    from secrun.runs.action import RunResult


@dataclass(frozen=True)
class ActionRun:
    """An action run in MuJoCo by :func:`run_action`.

    Attributes:
        result: everything the run left (:class:`secrun.runs.action.RunResult`: outcome, world, faults,
            times).
        trace: the JSONL trace it wrote, or None.
    """

    result: RunResult
    trace: Path | None = None

    @property
    def outcome(self) -> Outcome:
        return self.result.outcome

    @property
    def failure(self) -> Failure | None:
        return self.result.outcome.failure

    @property
    def faults(self) -> tuple[Any, ...]:
        """The faults injected, each with its ``onset`` [s] and ``target`` (what it acted on)."""
        return self.result.faults


def run_action(
    action: str | Path,
    scene: str | Path | None = None,
    *,
    inject: Sequence[str] = (),
    seed: int | None = None,
    retry: int | None = None,
    trace: str | Path | None = None,
) -> ActionRun:
    """Runs ``action`` in ``scene`` (default: its own, ``scenes/<stem>.yaml`` beside it) in MuJoCo.

    Args:
        action: a shipped action's name (``"put_on"``, as ``secrun put_on`` takes it), or an action file's
            path: an absolute one, or one relative to the folder of the test file being run (outside a
            pytest test, to the working folder).
        scene: the scene file, a path taken as ``action``'s is (None: the action's default scene).
        inject: faults as ``--inject`` takes them (``"knock@S3:role=obj2"``; ``secrun inject --list``).
        seed: the scene's randomised variant (None: the scene as written).
        retry: re-runs after a postcondition failure (None: the action's own ``retry``).
        trace: write the run's JSONL trace here (for ``secrun plot``; relative to the working folder),
            or None.

    Raises:
        NoSuchFile: the action or the scene names no file; the message says what was tried.
        SpecError, SceneError, FaultError: a bad file, a scene that cannot serve the action, a bad fault;
            raised from this call, without secrun's own frames in the traceback (the message is located).
    """
    __tracebackhide__ = True
    from secrun.report.trace import TraceWriter, run_summary
    from secrun.runs.action import run_files

    action = find_action(action)
    scene = find_scene(scene, action)

    writers: list[TraceWriter] = []

    def on_ready(world: Any) -> TraceWriter | None:
        if trace is None:
            return None
        writers.append(TraceWriter(trace, world, scene=scene, seed=seed))
        return writers[0]

    try:
        result = run_files(action, scene, seed=seed, retry=retry, faults=list(inject), on_ready=on_ready)
        for writer in writers:
            writer.summary(run_summary(result, scene, seed))
    except SecrunError as error:
        # The user's mistake, said in its message: the test's line, not secrun's internals, is the place.
        raise error.with_traceback(None) from error.__cause__
    finally:
        for writer in writers:
            writer.close()
    return ActionRun(result, Path(trace) if trace is not None else None)


__all__ = ("ActionRun", "run_action")
