"""secrun: manipulation actions as Semantic Event Chains, compiled to Moore machines, run in MuJoCo.

    import secrun
    result = secrun.run("put_on")        # a shipped action by name, or an action file, in its default scene
    print(result.outcome.success, result.sim_time)

:func:`load` (an action file to its model), :func:`compile` (to its machine), :func:`run` (in a scene, to a
:class:`RunResult`) are :mod:`secrun.api`'s, loaded on first use: ``import secrun`` alone loads neither
the models nor MuJoCo.
"""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING, Any

from secrun.exceptions import (
    ChainError,
    CompileError,
    FaultError,
    FaultNotMade,
    PrimitiveError,
    RobotModelError,
    SceneError,
    SecrunError,
    SpecError,
    SpecErrors,
    TraceFormatError,
)

if TYPE_CHECKING:
    from secrun.api import compile, load, run
    from secrun.runs.action import RunResult

__version__ = "0.1.0"

#: The names loaded on first use, and the module each comes from.
_LAZY = {
    "load": "secrun.api",
    "compile": "secrun.api",
    "run": "secrun.api",
    "RunResult": "secrun.runs.action",
}

__all__ = (
    "ChainError",
    "CompileError",
    "FaultError",
    "FaultNotMade",
    "PrimitiveError",
    "RobotModelError",
    "RunResult",
    "SceneError",
    "SecrunError",
    "SpecError",
    "SpecErrors",
    "TraceFormatError",
    "__version__",
    "compile",
    "load",
    "run",
)


def __getattr__(name: str) -> Any:
    if name not in _LAZY:
        raise AttributeError(f"module 'secrun' has no attribute {name!r}")
    value = getattr(importlib.import_module(_LAZY[name]), name)
    globals()[name] = value  # once found, an attribute like any other
    return value


def __dir__() -> list[str]:
    return sorted({*globals(), *_LAZY})
