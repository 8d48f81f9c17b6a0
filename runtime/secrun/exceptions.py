"""The errors secrun raises. Every error a user can cause is a SecrunError with an actionable message."""

from __future__ import annotations

from pathlib import Path


class SecrunError(Exception):
    """Base of every error secrun raises on purpose."""


class SpecError(SecrunError, ValueError):
    """A located problem in an action, scene or task file.

    Printed as ``path:line:col: code: message`` (line and column are 1-based).
    """

    def __init__(self, path: str | Path, line: int, col: int, code: str, message: str) -> None:
        self.path = str(path)
        self.line = line
        self.col = col
        self.code = code
        self.message = message
        super().__init__(f"{self.path}:{line}:{col}: {code}: {message}")

    def as_dict(self) -> dict[str, str | int]:
        """The finding for machines (``secrun lint --format json``)."""
        return {
            "path": self.path,
            "line": self.line,
            "col": self.col,
            "code": self.code,
            "message": self.message,
        }


class CompileError(SecrunError):
    """An action that validates but cannot be turned into a working machine."""


class RobotModelError(SecrunError):
    """The robot model is missing, malformed, or MuJoCo and Pinocchio disagree about it."""


class SceneError(SecrunError):
    """A scene that cannot be built or cannot serve its action."""


class FaultError(SecrunError, ValueError):
    """A fault that cannot be injected as written: an unknown fault, parameter, state, row or role.

    The message names the bad part and lists the valid choices (``secrun inject --list`` lists them all).
    """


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
