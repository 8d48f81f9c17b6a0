"""The errors secrun raises. Every error a user can cause is a SecrunError with an actionable message."""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path
from typing import Literal


class SecrunError(Exception):
    """Base of every error secrun raises on purpose."""


#: How much a finding matters: an ``error`` stops the file from loading; a ``warning`` is a chain the
#: primitives may not produce, which ``secrun lint`` reports but only fails on with ``--strict``.
Severity = Literal["error", "warning"]


#: What would end a finding's line (``str.splitlines`` breaks at each), written as its escape instead: a key
#: or value quoted with ``"\n"`` in it is shown as it is written, and the finding stays one line.
_LINE_BREAKS = str.maketrans({c: repr(c)[1:-1] for c in "\n\r\x0b\x0c\x1c\x1d\x1e\x85\u2028\u2029"})


def one_line(text: str) -> str:
    """``text`` with every line break escaped (``\\n``, ``\\u2028``, ...)."""
    return text.translate(_LINE_BREAKS)


class SpecError(SecrunError, ValueError):
    """A located problem in an action, scene or task file.

    Printed as ``path:line:col: code: message`` (line and column are 1-based) on one line, whatever the
    message quotes from the file; a warning's message reads ``warning: ...``, so the line keeps that form
    and still says how much it matters.
    """

    def __init__(
        self, path: str | Path, line: int, col: int, code: str, message: str, *, severity: Severity = "error"
    ) -> None:
        self.path = str(path)
        self.line = line
        self.col = col
        self.code = code
        self.message = one_line(message)
        self.severity: Severity = severity
        shown = f"warning: {self.message}" if severity == "warning" else self.message
        super().__init__(f"{one_line(self.path)}:{line}:{col}: {code}: {shown}")

    @property
    def is_warning(self) -> bool:
        """True for a warning (the file loads and runs; the chain may not come about as written)."""
        return self.severity == "warning"

    def as_dict(self) -> dict[str, str | int]:
        """The finding for machines (``secrun lint --format json``)."""
        return {
            "path": self.path,
            "line": self.line,
            "col": self.col,
            "code": self.code,
            "severity": self.severity,
            "message": self.message,
        }


#: Findings printed for one file before the rest are only counted (``secrun lint FILE`` lists them all).
SHOWN = 20


def finding_lines(findings: Sequence[SpecError], limit: int = SHOWN) -> list[str]:
    """One line per finding, the first ``limit`` of them, then ``... and N more``."""
    lines = [str(f) for f in findings[:limit]]
    rest = len(findings) - len(lines)
    if rest:
        paths = sorted({f.path for f in findings})
        lines.append(f"... and {rest} more (`secrun lint {' '.join(paths)}` lists them all)")
    return lines


class SpecErrors(SpecError):
    """Every located error of one file, raised at once so that none waits for the next attempt.

    It reads as its first error (``code``, ``line``, ``col``, ``message``) for code that expects one;
    ``str()`` is one line per error, at most :data:`SHOWN` of them, then how many more there are.

    Attributes:
        errors: all of them, in file order.
    """

    def __init__(self, errors: Sequence[SpecError]) -> None:
        if not errors:
            raise ValueError("SpecErrors needs at least one error")
        self.errors: tuple[SpecError, ...] = tuple(errors)
        first = self.errors[0]
        super().__init__(first.path, first.line, first.col, first.code, first.message)
        self.args = (str(self),)

    def __str__(self) -> str:
        return "\n".join(finding_lines(self.errors))


def raise_all(problems: Sequence[SecrunError]) -> None:
    """Raise every problem at once (:class:`SpecErrors` when all are located), or do nothing for none.

    A scene built in code has no file to point into, so its problems are plain errors: the first is raised.
    """
    if not problems:
        return
    located = [p for p in problems if isinstance(p, SpecError)]
    if len(located) == len(problems):
        raise located[0] if len(located) == 1 else SpecErrors(located)
    raise problems[0]


class CompileError(SecrunError):
    """An action that validates but cannot be turned into a working machine."""


class ChainError(SecrunError, ValueError):
    """A semantic event chain that cannot be built or compared as given: rows of unequal length, a value
    that is not N, T or A, a row label given twice, a pair that names one object twice.

    The message names the bad row or value and lists the valid choices.
    """


class TraceFormatError(SecrunError, ValueError):
    """A file that is not a trace this secrun reads: no ``secrun-trace`` header of the current version on its
    first line (an older secrun wrote it, or it is no trace at all), or a line that is not a trace record.

    Printed as ``path:line:col: code: message`` on one line (codes ``old-trace``, ``not-a-trace``).
    """

    def __init__(self, path: str | Path, line: int, col: int, code: str, message: str) -> None:
        self.path, self.line, self.col, self.code = str(path), line, col, code
        self.message = one_line(message)
        super().__init__(f"{one_line(self.path)}:{line}:{col}: {code}: {self.message}")


class RobotModelError(SecrunError):
    """The robot model is missing, malformed, or MuJoCo and Pinocchio disagree about it."""


class SceneError(SecrunError):
    """A scene that cannot be built or cannot serve its action."""


class FaultError(SecrunError, ValueError):
    """A fault that cannot be injected as written: an unknown fault, parameter, state, row or role.

    The message names the bad part and lists the valid choices (``secrun inject --list`` lists them all).
    """


class FaultNotMade(FaultError):
    """A well-formed fault that this scene or this run cannot make: the role's object cannot be moved (a
    fixed table knocked), no room for an obstacle where the mover is at onset, a trigger that never came
    in a run that succeeded. Bad input as a misspelt fault is: a run that says nothing of it would pass a
    failure-injection test that tested nothing.

    Attributes:
        fault: the fault as written. reason: why it cannot be made.
        state: the state it was to start in, when the run told (None: known from the scene, before the run).
        time: the run's time then [s], or None.
        never: True when the run succeeded without the fault's trigger ever coming.
    """

    def __init__(
        self,
        fault: str,
        reason: str,
        *,
        state: str | None = None,
        time: float | None = None,
        never: bool = False,
    ) -> None:
        self.fault, self.reason = fault, one_line(reason)
        self.state, self.time, self.never = state, time, never
        if never:
            head = "was never made, in a run that succeeded"
        elif state is None:
            head = "cannot be made in this scene"
        else:
            head = f"cannot be made at its onset in {state} ({time or 0.0:.2f} s)"
        super().__init__(f"fault {fault!r} {head}: {self.reason}")


class PrimitiveError(SecrunError):
    """A primitive that cannot run: unreachable target, joint limit, missing object.

    Attributes:
        primitive: the primitive's label, e.g. ``move(above_obj1)``.
        target: what it was asked to reach, in words.
    """

    def __init__(self, primitive: str, message: str, target: str = "") -> None:
        self.primitive = primitive
        self.target = target
        super().__init__(f"{primitive}: {message}")
