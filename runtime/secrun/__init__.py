"""secrun: manipulation actions as Semantic Event Chains, compiled to Moore machines, run in MuJoCo."""

from secrun.exceptions import (
    ChainError,
    CompileError,
    FaultError,
    PrimitiveError,
    RobotModelError,
    SceneError,
    SecrunError,
    SpecError,
    SpecErrors,
    TraceFormatError,
)

__version__ = "0.1.0"

__all__ = (
    "ChainError",
    "CompileError",
    "FaultError",
    "PrimitiveError",
    "RobotModelError",
    "SceneError",
    "SecrunError",
    "SpecError",
    "SpecErrors",
    "TraceFormatError",
    "__version__",
)
