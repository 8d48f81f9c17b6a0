"""What every fault shares: how it is written, when it starts, how long it lasts, and its lifecycle.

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

import dataclasses
import math
import typing
from dataclasses import dataclass, field
from enum import Enum
from typing import TYPE_CHECKING, Any, ClassVar, Literal

import numpy as np

from secrun.exceptions import FaultError
from secrun.fsm import Event, EventKind, Execution, Hook, Machine, Outcome
from secrun.spec import PAIR_NAMES, RelationValue, pair_label

if TYPE_CHECKING:
    from secrun.fsm import World

#: The trigger keys every fault takes, with what they mean (for ``secrun inject --list``).
TRIGGER_KEYS: dict[str, str] = {
    "after": "seconds after the trigger (entering the state, the relation change, the primitive) [s]",
    "when": "a relation change in the state that starts it, ROW:VALUE (R1:T, obj1-place:N)",
    "at": "one of the state's primitives starting: its label or 0-based index in the state's outputs",
    "lasts": "seconds, or state (until the machine leaves the state), retry (until the state's outputs "
    "are re-run), run (to the end)",
}
LASTS_WORDS = ("run", "state", "retry")


class Row(int):
    """A relation row, 0-based (R1 is 0), written ``R1``..``R6`` or by its pair name ``tool-obj1``."""

    @classmethod
    def parse(cls, text: str) -> Row:
        word = text.strip()
        if word.upper().startswith("R") and word[1:].isdigit() and 1 <= int(word[1:]) <= 6:
            return cls(int(word[1:]) - 1)
        if word in PAIR_NAMES:
            return cls(PAIR_NAMES.index(word))
        raise ValueError(f"{text!r} is not a relation: write R1..R6 or a pair ({', '.join(PAIR_NAMES)})")

    def __str__(self) -> str:
        return pair_label(self)


@dataclass(frozen=True)
class Trigger:
    """When a fault starts and how long it lasts (see the module docstring for the keys).

    Attributes:
        state: the state that arms it (``S3``); None arms it at the start of the run.
        after: delay after the trigger [s].
        when: a row and the value it must become (debounced) while the state runs.
        at: the 0-based index, in the state's outputs, of the primitive that must start.
        lasts: seconds, or ``run``, ``state`` or ``retry``.
    """

    state: str | None = None
    after: float = 0.0
    when: tuple[Row, RelationValue] | None = None
    at: int | None = None
    lasts: float | str = "run"

    def describe(self) -> str:
        parts = [f"in {self.state}" if self.state else "from the start"]
        if self.when is not None:
            parts.append(f"once {pair_label(self.when[0])} becomes {self.when[1].value}")
        if self.at is not None:
            parts.append(f"when its primitive {self.at} starts")
        if self.after:
            parts.append(f"{self.after:g} s later")
        return ", ".join(parts)


@dataclass(frozen=True)
class FaultSpec:
    """A fault as written, parsed but not yet bound to a fault class (:func:`parse_fault`).

    Attributes:
        text: the whole specification, for messages. name: the fault's name. state: ``S3`` or None.
        params: ``key=value`` pairs in order, values as written.
    """

    text: str
    name: str
    state: str | None
    params: tuple[tuple[str, str], ...]


def parse_fault(text: str) -> FaultSpec:
    """Splits ``NAME[@STATE][:key=value,...]``.

    Raises:
        FaultError: the text is not of that form (says which part is wrong).
    """
    head, _, tail = text.strip().partition(":")
    name, _, state = head.partition("@")
    name = name.strip()
    if not name:
        raise FaultError(f"fault {text!r}: write NAME[@STATE][:key=value,...], e.g. knock@S3:role=obj2")
    state = state.strip() or None
    if state is not None and not (state[0] in "Ss" and state[1:].isdigit()):
        raise FaultError(f"fault {text!r}: {state!r} is not a state; write @S1, @S2, ...")
    params = []
    for item in filter(None, (part.strip() for part in tail.split(","))):
        key, eq, value = item.partition("=")
        if not eq or not key.strip():
            raise FaultError(f"fault {text!r}: {item!r} is not key=value")
        params.append((key.strip(), value.strip()))
    return FaultSpec(text.strip(), name, state.upper() if state else None, tuple(params))


#: Every fault class by name (filled by :func:`register`).
FAULTS: dict[str, type[Fault]] = {}


def register(cls: type[Fault]) -> type[Fault]:
    """Class decorator: adds a fault to :data:`FAULTS`; a second class of the same name is an error."""
    if cls.name in FAULTS:
        raise ValueError(f"a fault named {cls.name!r} is already registered ({FAULTS[cls.name].__name__})")
    FAULTS[cls.name] = cls
    return cls


#: The default of a parameter that must be given.
REQUIRED = dataclasses.MISSING


def parameters(cls: type[Fault]) -> list[tuple[str, str, Any, str]]:
    """A fault class's own parameters: (name, type in words, default or REQUIRED, what it means)."""
    hints = typing.get_type_hints(cls)
    out = []
    for f in dataclasses.fields(cls):
        if f.name == "trigger" or not f.init:
            continue
        out.append((f.name, _type_words(hints[f.name]), f.default, f.metadata.get("doc", "")))
    return out


def _type_words(kind: Any) -> str:
    args = typing.get_args(kind)
    if type(None) in args:  # X | None: optional
        return _type_words(next(a for a in args if a is not type(None))) + " | none"
    if typing.get_origin(kind) is Literal:
        return " | ".join(str(a) for a in typing.get_args(kind))
    if isinstance(kind, type) and issubclass(kind, Enum):
        return " | ".join(m.value for m in kind)
    if kind is Row:
        return "R1..R6 | pair"
    return getattr(kind, "__name__", str(kind))


def _coerce(text: str, kind: Any, where: str) -> Any:
    """``text`` as a value of ``kind`` (float, int, bool, an Enum, a Literal, Row, str)."""
    try:
        if type(None) in typing.get_args(kind):  # X | None
            (kind,) = [a for a in typing.get_args(kind) if a is not type(None)]
        if typing.get_origin(kind) is Literal:
            choices = typing.get_args(kind)
            if text not in choices:
                raise ValueError(f"{text!r} is not one of {', '.join(map(str, choices))}")
            return text
        if kind is bool:
            words = {"true": True, "yes": True, "1": True, "false": False, "no": False, "0": False}
            if text.lower() not in words:
                raise ValueError(f"{text!r} is not true or false")
            return words[text.lower()]
        if kind is float:
            value = float(text)
            if not math.isfinite(value):
                raise ValueError(f"{text!r} is not a finite number")
            return value
        if kind is int:
            return int(text)
        if isinstance(kind, type) and issubclass(kind, Enum):
            try:
                return kind(text)
            except ValueError:
                raise ValueError(f"{text!r} is not one of {', '.join(m.value for m in kind)}") from None
        if hasattr(kind, "parse"):
            return kind.parse(text)
        return text
    except ValueError as err:
        raise FaultError(f"{where}: {err}") from None


def _trigger(spec: FaultSpec, machine: Machine | None, given: dict[str, str]) -> Trigger:
    where = f"fault {spec.text!r}"
    if spec.state is not None and machine is not None and spec.state not in machine.states:
        raise FaultError(
            f"{where}: {machine.name} has no state {spec.state}; its states are {', '.join(machine.states)}"
        )
    after = _coerce(given.pop("after", "0"), float, f"{where}: after")
    if after < 0:
        raise FaultError(f"{where}: after {after:g} is negative; give seconds >= 0")
    when = None
    if "when" in given:
        row_text, colon, value_text = given.pop("when").partition(":")
        if not colon:
            raise FaultError(f"{where}: when needs ROW:VALUE, e.g. when=R1:T")
        when = (
            _coerce(row_text, Row, f"{where}: when"),
            _coerce(value_text.upper(), RelationValue, f"{where}: when"),
        )
    at_text = given.pop("at", None)
    at: int | None = None
    if at_text is not None:
        if spec.state is None:
            raise FaultError(f"{where}: at names a primitive of a state; add @STATE")
        if at_text.isdigit():
            at = int(at_text)
        if machine is not None:
            labels = [p.label for p in machine.outputs[machine.states.index(spec.state)]]
            if at is None and at_text in labels:
                at = labels.index(at_text)
            if at is None or at >= len(labels):
                raise FaultError(
                    f"{where}: {spec.state} has no primitive {at_text!r}; its outputs are "
                    + ", ".join(f"{i}: {label}" for i, label in enumerate(labels))
                )
        elif at is None:
            raise FaultError(f"{where}: at={at_text!r}: give the primitive's 0-based index")
    lasts_text = given.pop("lasts", "run")
    lasts: float | str = lasts_text
    if lasts_text not in LASTS_WORDS:
        lasts = _coerce(lasts_text, float, f"{where}: lasts (seconds or {', '.join(LASTS_WORDS)})")
        if lasts <= 0:
            raise FaultError(f"{where}: lasts {lasts:g} must be positive")
    return Trigger(spec.state, after, when, at, lasts)


def build_fault(spec: FaultSpec | str, machine: Machine | None = None) -> Fault:
    """The fault ``spec`` names, its parameters checked (against ``machine``'s states, when given).

    Raises:
        FaultError: unknown fault or parameter, a value of the wrong kind, an unknown state or primitive.
    """
    spec = parse_fault(spec) if isinstance(spec, str) else spec
    cls = FAULTS.get(spec.name)
    if cls is None:
        raise FaultError(
            f"fault {spec.text!r}: no fault named {spec.name!r}; known: {', '.join(sorted(FAULTS))}"
        )
    given = dict(spec.params)
    if len(given) != len(spec.params):
        raise FaultError(f"fault {spec.text!r}: a key is given twice")
    trigger = _trigger(spec, machine, given)
    hints = typing.get_type_hints(cls)
    own = {name for name, *_ in parameters(cls)}
    unknown = sorted(set(given) - own)
    if unknown:
        valid = ", ".join(sorted(own | set(TRIGGER_KEYS)))
        raise FaultError(f"fault {spec.text!r}: {spec.name} has no parameter {unknown[0]!r}; valid: {valid}")
    missing = [name for name, _, default, _ in parameters(cls) if default is REQUIRED and name not in given]
    if missing:
        raise FaultError(f"fault {spec.text!r}: {spec.name} needs {missing[0]}=...")
    values = {k: _coerce(v, hints[k], f"fault {spec.text!r}: {k}") for k, v in given.items()}
    fault = cls(trigger=trigger, **values)
    fault.spec = spec
    fault.check()
    return fault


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


def describe_catalogue() -> list[dict[str, Any]]:
    """Every registered fault: name, whether it is physical, its summary and its parameters."""
    return [
        {
            "name": name,
            "physical": cls.physical,
            "summary": cls.summary,
            "parameters": [
                {
                    "name": n,
                    "type": t,
                    "default": None if d is REQUIRED else d,
                    "required": d is REQUIRED,
                    "doc": doc,
                }
                for n, t, d, doc in parameters(cls)
            ],
        }
        for name, cls in sorted(FAULTS.items())
    ]


__all__ = (
    "FAULTS",
    "LASTS_WORDS",
    "CannotApply",
    "REQUIRED",
    "TRIGGER_KEYS",
    "Fault",
    "FaultSpec",
    "Phase",
    "Row",
    "Trigger",
    "build_fault",
    "describe_catalogue",
    "parameters",
    "parse_fault",
    "register",
)
