"""Assertions on a run's outcome that say everything when they fail: the whole diagnosis, not a bool.

A failure-injection test checks three things of a failure — its kind, the state it happened in and the
relation at fault — and, when one differs, needs to see all of them, the sentence, the faults injected
(with their onset times) and where the trace is, to know why without re-running anything. Each helper
hides itself from pytest's traceback (``__tracebackhide__``): a failing assertion shows the test's line and
the diagnosis.
"""

from __future__ import annotations

from typing import Any

from secrun.fsm import Failure, FailureKind, Outcome
from secrun.spec import PAIR_NAMES, pair_label


def _outcome(run: Any) -> Outcome:
    """The outcome of an ActionRun, a RunResult or an Outcome."""
    __tracebackhide__ = True
    outcome = run if isinstance(run, Outcome) else getattr(run, "outcome", None)
    if not isinstance(outcome, Outcome):
        raise TypeError(
            f"{type(run).__name__} is not a run: give an ActionRun (secrun_run, run_action), a RunResult "
            "(secrun.run) or an Outcome (secrun.fsm.execute)"
        )
    return outcome


def _kind(kind: FailureKind | str) -> FailureKind:
    """A failure kind from its value (``"postcondition"``) or the enum."""
    __tracebackhide__ = True
    try:
        return FailureKind(kind)
    except ValueError:
        kinds = ", ".join(k.value for k in FailureKind)
        raise ValueError(f"{kind!r} is not a failure kind: write one of {kinds}") from None


def _row(relation: str | int) -> int:
    """A relation as a 0-based row: ``"R6"``, ``"obj2-place"`` or 5."""
    __tracebackhide__ = True
    if isinstance(relation, int):
        return relation
    word = relation.strip()
    if word.upper().startswith("R") and word[1:].isdigit() and 1 <= int(word[1:]) <= 6:
        return int(word[1:]) - 1
    if word in PAIR_NAMES:
        return PAIR_NAMES.index(word)
    raise ValueError(f"{relation!r} is not a relation: write R1..R6 or a pair ({', '.join(PAIR_NAMES)})")


def describe(run: Any) -> str:
    """The whole diagnosis of a run, several lines: result, failure, relations, faults, states, trace."""
    __tracebackhide__ = True
    outcome = _outcome(run)
    lines = []
    failure = outcome.failure
    if failure is None:
        lines.append(f"the action succeeded in {outcome.state} after {outcome.time:.2f} s")
    else:
        where = ", ".join(m.label for m in failure.mismatches) or "no relation"
        lines.append(
            f"the action failed: {failure.kind.value} in {failure.state} at {failure.time:.2f} s on {where}"
        )
        lines.append(f"  {failure.sentence}")
        for m in failure.mismatches:
            lines.append(
                f"  {m.label}: expected {m.expected_text}, observed {m.observed_text} ({m.sensor.value})"
            )
        if failure.primitive:
            lines.append(f"  running: {failure.primitive}")
    lines.append(
        f"  states visited: {' → '.join(outcome.visited)}"
        + (f" ({outcome.retries} retries)" if outcome.retries else "")
    )
    for fault in getattr(run, "faults", ()):
        onset = "never started" if fault.onset is None else f"onset {fault.onset:.2f} s"
        lines.append(f"  fault {fault.label}: {onset}{', ' + fault.target if fault.target else ''}")
    trace = getattr(run, "trace", None)
    if trace is not None:
        lines.append(f"  trace: {trace}  (secrun plot {trace} -o failure.png)")
    return "\n".join(lines)


def assert_succeeds(run: Any) -> Outcome:
    """Asserts the action reached its final state; returns the outcome.

    Raises:
        AssertionError: with :func:`describe`'s whole diagnosis.
    """
    __tracebackhide__ = True  # pytest shows the test's line and this message, not this function's source
    outcome = _outcome(run)
    if not outcome.success:
        raise AssertionError("expected the action to succeed, but\n" + describe(run))
    return outcome


def assert_fails(
    run: Any,
    kind: FailureKind | str | None = None,
    state: str | None = None,
    relation: str | int | None = None,
) -> Failure:
    """Asserts the action failed, and (each when given) with this kind, in this state, on this relation.

    Args:
        run: an :class:`~secrun.testing.ActionRun`, a ``RunResult`` or an ``Outcome``.
        kind: ``"constant_violation"``, ``FailureKind.POSTCONDITION``, ...
        state: ``"S3"``.
        relation: the row at fault: ``"R6"``, ``"obj2-place"`` or 5; it must be among the relations the
            failure names.

    Returns:
        The failure.

    Raises:
        AssertionError: with :func:`describe`'s whole diagnosis and what was expected.
    """
    __tracebackhide__ = True  # pytest shows the test's line and this message, not this function's source
    outcome = _outcome(run)
    failure = outcome.failure
    wanted = _kind(kind) if kind is not None else None
    row = _row(relation) if relation is not None else None
    expected = " ".join(
        part
        for part in (
            wanted.value if wanted else "a failure",
            f"in {state}" if state else "",
            f"on {pair_label(row)}" if row is not None else "",
        )
        if part
    )
    if failure is None:
        raise AssertionError(f"expected {expected}, but\n" + describe(run))
    wrong = (
        (wanted is not None and failure.kind is not wanted)
        or (state is not None and failure.state != state)
        or (row is not None and row not in {m.row for m in failure.mismatches})
    )
    if wrong:
        raise AssertionError(f"expected {expected}, but\n" + describe(run))
    return failure


__all__ = ("assert_fails", "assert_succeeds", "describe")
