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

A fault that cannot be made is bad input, never a run that goes on without it: what the built scene tells
is refused when the fault is bound (:meth:`Fault.bind`); what only the onset tells (no room for an
obstacle where the mover is then) ends the run there, with a ``fault`` event of phase ``not_made`` that
gives the reason and a :class:`~secrun.exceptions.FaultNotMade`; a fault whose trigger never came in a
run that succeeded is recorded the same way at the run's end, and :func:`check_made` raises for it.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from enum import Enum
from typing import TYPE_CHECKING, Any, ClassVar

import numpy as np

from secrun.exceptions import FaultNotMade
from secrun.fsm import Event, EventKind, Execution, Hook, Outcome
from secrun.sim.faults.syntax import FaultSpec, Row, Trigger, parameters
from secrun.spec import pair_label

if TYPE_CHECKING:
    from secrun.fsm import World


class CannotApply(Exception):
    """Raised by a fault's ``apply`` when the world, at onset, offers no way to make it (no room for an
    obstacle): the run stops there with a :class:`~secrun.exceptions.FaultNotMade` that says why, rather
    than going on without the fault or acting on something else."""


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
        not_made: why it was not made (at its onset, or its trigger never came in a run that succeeded),
            or "".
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
    not_made: str = field(default="", init=False)
    _execution: Execution | None = field(default=None, init=False, repr=False)
    _state: int = field(default=-1, init=False, repr=False)
    _condition_at: float | None = field(default=None, init=False, repr=False)

    # -- what subclasses implement --------------------------------------------------------------------

    def check(self) -> None:
        """Checks the parameters together (raise FaultError); called once, after they are set."""

    def bind(self, world: World, rng: np.random.Generator) -> None:
        """Called once before the run with the world the fault will act on (and a seeded generator).

        Raises:
            FaultNotMade: the fault cannot be made in this world (a role unbound, a fixed object to move).
        """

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
        elif self.phase is not Phase.OVER and outcome.success:
            # A success without the fault tested nothing: say so (check_made raises for it).
            self._record_not_made(self._never_came(outcome))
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
            self._record_not_made(str(why))
            execution = self.execution
            state = execution.machine.states[execution.state]
            raise FaultNotMade(self.label, self.not_made, state=state, time=self.now) from None
        self.phase = Phase.ACTIVE
        self.onset = self.now
        self.execution.emit(EventKind.FAULT, self._record("onset"))
        if self.spent:
            self._end()

    def _record_not_made(self, reason: str) -> None:
        self.phase, self.not_made = Phase.OVER, reason
        self.execution.emit(EventKind.FAULT, {**self._record("not_made"), "reason": reason})

    def _never_came(self, outcome: Outcome) -> str:
        """Why the trigger never came in a run that ended (``outcome``), in words."""
        trigger, machine = self.trigger, self.execution.machine
        state = trigger.state or "the run"
        if self.phase is Phase.WAITING:
            return f"the run never entered {state}"
        if self._condition_at is not None:
            return (
                f"the run ended {outcome.time - self._condition_at:.2f} s after its trigger, before "
                f"after={trigger.after:g} s"
            )
        missing = []
        if trigger.when is not None:
            row, value = trigger.when
            missing.append(f"{pair_label(row)} never became {value.value} once {state} was entered")
        if trigger.at is not None and trigger.state is not None:
            label = machine.outputs[machine.states.index(trigger.state)][trigger.at].label
            missing.append(f"{trigger.state}'s primitive {trigger.at} ({label}) never started")
        return "; ".join(missing) or f"it never set in after {state} began"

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


def check_made(faults: Sequence[Fault]) -> None:
    """Raises for the first of ``faults`` (bound to a run that has ended) that was never made.

    Raises:
        FaultNotMade: a fault whose trigger never came although the run succeeded.
    """
    for fault in faults:
        if fault.not_made:
            state = fault.trigger.state
            raise FaultNotMade(fault.label, fault.not_made, state=state, never=True)


__all__ = ("CannotApply", "Fault", "Phase", "check_made")
