"""How a fault is written and checked: ``NAME[@STATE][:key=value,...]``, its trigger keys, its parameters.

``parse_fault`` splits the text; ``build_fault`` finds the fault class in the registry (:data:`FAULTS`,
filled by ``@register``), checks every key against the class's own parameters (a dataclass field each, with
its type and a one-line ``doc``) and the trigger keys, converts each value to its type, and checks states and
primitives against the machine when one is given. Every refusal is a :class:`~secrun.exceptions.FaultError`
that quotes the fault as written and lists the valid choices. What a fault *does* once built is
:mod:`secrun.sim.faults.base`'s lifecycle.
"""

from __future__ import annotations

import dataclasses
import math
import typing
from dataclasses import dataclass
from enum import Enum
from typing import TYPE_CHECKING, Any, Literal

from secrun.exceptions import FaultError
from secrun.fsm import Machine
from secrun.spec import PAIR_NAMES, RelationValue, pair_label

if TYPE_CHECKING:
    from secrun.sim.faults.base import Fault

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
    "REQUIRED",
    "TRIGGER_KEYS",
    "FaultSpec",
    "Row",
    "Trigger",
    "build_fault",
    "describe_catalogue",
    "parameters",
    "parse_fault",
    "register",
)
