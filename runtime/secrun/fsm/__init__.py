"""The fsm layer: an action compiled to a Moore machine, a monitor that names failures, and the executor.

Runs against the :class:`World` protocol, so the same machine drives MuJoCo (``secrun.sim``) or a script
(``secrun.testing``). Imports only the spec layer.
"""

from secrun.fsm.events import Event, EventKind, Listener
from secrun.fsm.executor import Outcome, execute
from secrun.fsm.failure import Failure, FailureKind, Mismatch
from secrun.fsm.hooks import Execution, Hook, ListenerHook
from secrun.fsm.machine import Machine, check_machine, compile_action, compile_file
from secrun.fsm.monitor import Monitor
from secrun.fsm.world import Misplacement, Placing, Progress, Relations, Shortfall, World

__all__ = (
    "Event",
    "EventKind",
    "Execution",
    "Failure",
    "FailureKind",
    "Hook",
    "Listener",
    "ListenerHook",
    "Machine",
    "Misplacement",
    "Mismatch",
    "Monitor",
    "Outcome",
    "Placing",
    "Progress",
    "Relations",
    "Shortfall",
    "World",
    "check_machine",
    "compile_action",
    "compile_file",
    "execute",
)
