"""What every fault shares: when it starts, how long it lasts, and its lifecycle (how it is written:
:mod:`secrun.sim.faults.syntax`).

A fault is written ``NAME[@STATE][:key=value,...]`` (the CLI's ``--inject``)::

    knock@S3:role=obj2                 an upward push on obj2 while the machine is in S3
    displace@S1:role=obj1,dx=0.1,at=3  obj1 moved 10 cm along x when S1's fourth primitive starts
    stuck@S1:row=R1                    the tactile row held at what it reads when S1 is entered
    flicker:row=obj1-place,p=0.5       random flips of R5 from the start of the run

Every fault takes the **trigger** keys: ``after`` (seconds after the trigger, default 0), ``when`` (a
relation change in the state, ``R1:T`` = once the debounced R1 becomes T), ``at`` (one of the state's
primitives starting: its label or its 0-based index in the state's outputs) and ``lasts`` (seconds, or
``state`` = until the machine leaves the state, ``retry`` = until the state's outputs are run again, or
``run``, the default). Without ``@STATE`` the fault is armed at the start of the run. The other keys are
the fault's own parameters (``secrun inject --list`` prints them with their defaults).

A fault is a :class:`secrun.fsm.Hook`: it arms when its state is entered, waits for its trigger, then
``apply`` acts (onset), ``tick`` runs every control tick while it lasts, and ``clear`` undoes what it did.
Onset and clear are events of the run (kind ``fault``), so traces record each fault with its name,
parameters, target and onset time. An onset due at the moment a state is entered happens before that
state's outputs start, so a target moved out of reach is found by the move that would go there.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from enum import Enum
from typing import TYPE_CHECKING, Any, ClassVar

import numpy as np

from secrun.fsm import Event, EventKind, Execution, Hook, Outcome
from secrun.sim.faults.syntax import FaultSpec, Row, Trigger, parameters

if TYPE_CHECKING:
    from secrun.fsm import World


class CannotApply(Exception):
    """Raised by a fault's ``apply`` when the world, at onset, offers no way to make it (no room for an
    obstacle): the fault is then skipped, and says why, instead of acting on something else."""


class Phase(str, Enum):
    """Where a fault is in its lifecycle."""

    WAITING = "waiting"
    """Not armed: its state has not been entered."""
    ARMED = "armed"
    """Its state was entered; waiting for the trigger's condition and delay."""
    ACTIVE = "active"
    """Acting on the world."""
    OVER = "over"
    """Cleared, or never to start."""


@dataclass(kw_only=True)
class Fault(Hook):
    """A fault: its trigger, and the lifecycle that fires it (subclasses: ``apply``, ``tick``, ``clear``).

    Attributes:
        trigger: when it starts and how long it lasts.
        phase: where it is in its lifecycle. onset: the world time it started [s], or None.
        target: what it acted on, in words (set by ``apply``).
        skipped: why it could not be made at its onset (:class:`CannotApply`), or "".
    """

    #: The name it is written with.
    name: ClassVar[str] = ""
    #: One line on what it does, for ``secrun inject --list``.
    summary: ClassVar[str] = ""
    #: True when it acts on the simulation (a MuJoCo world); False for sensor faults.
    physical: ClassVar[bool] = True

    trigger: Trigger = field(default_factory=Trigger)
    spec: FaultSpec | None = field(default=None, init=False, repr=False)
    phase: Phase = field(default=Phase.WAITING, init=False)
    onset: float | None = field(default=None, init=False)
    target: str = field(default="", init=False)
    skipped: str = field(default="", init=False)
    _execution: Execution | None = field(default=None, init=False, repr=False)
    _state: int = field(default=-1, init=False, repr=False)
    _condition_at: float | None = field(default=None, init=False, repr=False)

    # -- what subclasses implement --------------------------------------------------------------------

    def check(self) -> None:
        """Checks the parameters together (raise FaultError); called once, after they are set."""

    def bind(self, world: World, rng: np.random.Generator) -> None:
        """Called once before the run with the world the fault will act on (and a seeded generator)."""

    def apply(self) -> str:
        """Acts on the world at onset; returns what it acted on, in words."""
        raise NotImplementedError

    def tick(self) -> None:
        """Called before every control tick while the fault lasts."""

    def clear(self) -> None:
        """Undoes what ``apply`` (and ``tick``) changed: the fault is over and the world goes on."""

    def restore(self) -> None:
        """The run ended while the fault still acted: undo what a later run in this model would inherit
        (model arrays, actuators), leaving the world as the fault left it. Default: :meth:`clear`."""
        self.clear()

    @property
    def spent(self) -> bool:
        """True once the fault has done all it does (an impulse delivered): it then clears itself."""
        return False

    # -- the lifecycle (secrun.fsm.Hook) ----------------------------------------------------------------

    @property
    def params(self) -> dict[str, Any]:
        """Its own parameters and their values (enums and rows as written)."""
        out: dict[str, Any] = {}
        for name, *_ in parameters(type(self)):
            value = getattr(self, name)
            out[name] = (
                value.value if isinstance(value, Enum) else str(value) if isinstance(value, Row) else value
            )
        return out

    @property
    def label(self) -> str:
        """How it was written (or its name)."""
        return self.spec.text if self.spec is not None else self.name

    @property
    def now(self) -> float:
        assert self._execution is not None, "the fault is not part of a run"
        return self._execution.time

    @property
    def execution(self) -> Execution:
        assert self._execution is not None, "the fault is not part of a run"
        return self._execution

    def on_start(self, execution: Execution) -> None:
        self._execution = execution
        if self.trigger.state is None:
            self._arm(0)

    def on_state(self, index: int, name: str, attempt: int) -> None:
        lasts = self.trigger.lasts
        if self.phase is Phase.ACTIVE:
            leaving = lasts == "state" and index != self._state
            retried = lasts == "retry" and index == self._state and attempt > 0
            if leaving or retried:
                self._end()
            return
        if self.phase is Phase.WAITING and self.trigger.state == name and attempt == 0:
            self._arm(index)

    def on_event(self, event: Event) -> None:
        if self.phase is not Phase.ARMED or self._condition_at is not None:
            return
        trigger = self.trigger
        if trigger.when is not None and event.kind is EventKind.RELATIONS:
            row, value = trigger.when
            if row in event.data.get("rows", ()) and event.relations[row] is value:
                self._condition_met(event.time)
        elif (
            trigger.at is not None
            and event.kind is EventKind.PRIMITIVE_START
            and event.data.get("index") == trigger.at
            and self.execution.state == self._state
        ):
            self._condition_met(event.time)

    def before_tick(self) -> None:
        if self.phase is Phase.ARMED:
            self._try_onset()
        elif self.phase is Phase.ACTIVE:
            lasts = self.trigger.lasts
            if isinstance(lasts, float) and self.now - (self.onset or 0.0) >= lasts - 1e-9:
                self._end()
            else:
                self.tick()
                if self.spent:
                    self._end()

    def on_end(self, outcome: Outcome) -> None:
        if self.phase is Phase.ACTIVE:
            self.restore()  # the run is over: restore quietly, after its END event
        self.phase = Phase.OVER

    def _arm(self, index: int) -> None:
        self.phase = Phase.ARMED
        self._state = index
        if self.trigger.when is None and self.trigger.at is None:
            self._condition_met(self.now)

    def _condition_met(self, time: float) -> None:
        self._condition_at = time
        self._try_onset()

    def _try_onset(self) -> None:
        due = self._condition_at
        if due is None or self.now < due + self.trigger.after - 1e-9:
            return
        try:
            self.target = self.apply()
        except CannotApply as why:
            self.phase, self.skipped = Phase.OVER, str(why)
            self.execution.emit(EventKind.FAULT, {**self._record("skipped"), "reason": self.skipped})
            return
        self.phase = Phase.ACTIVE
        self.onset = self.now
        self.execution.emit(EventKind.FAULT, self._record("onset"))
        if self.spent:
            self._end()

    def _end(self) -> None:
        self.clear()
        self.phase = Phase.OVER
        self.execution.emit(EventKind.FAULT, self._record("clear"))

    def _record(self, phase: str) -> dict[str, Any]:
        return {
            "phase": phase,
            "name": self.name,
            "fault": self.label,
            "params": self.params,
            "trigger": self.trigger.describe(),
            "target": self.target,
            "onset": self.onset,
        }


__all__ = ("CannotApply", "Fault", "Phase")
