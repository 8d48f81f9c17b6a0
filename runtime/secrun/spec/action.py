"""The action file: the contract users write (docs/design.md §3, seed 002 §II).

The relations and the SEC rows are both keyed by the pair names ``tool-obj1`` ... ``obj2-place`` so that
a row can never be misread by its position; the row order R1..R6 is fixed by :data:`PAIRS`.
"""

from __future__ import annotations

import re
from functools import cached_property
from typing import Annotated, NamedTuple

from pydantic import AfterValidator, Field

from secrun.spec.base import Model
from secrun.spec.positions import Position
from secrun.spec.primitives import OutputItem, Primitive, primitive_of
from secrun.spec.vocabulary import PAIR_NAMES, Capability, Contact, RelationType, RelationValue, Role, Sensor

#: One SEC row as written: letters N, T or A separated by blanks, e.g. ``"N T T T N"``.
ROW_PATTERN = r"^\s*[NTA](\s+[NTA])*\s*$"
_NAME = r"^[a-z][a-z0-9_]*$"
_STATE = re.compile(r"^S([1-9][0-9]*)$")


def _capabilities(value: Capability | tuple[Capability, ...]) -> tuple[Capability, ...]:
    caps = value if isinstance(value, tuple) else (value,)
    if Capability.UNUSED in caps and len(caps) > 1:
        raise ValueError("'unused' cannot be combined with other capabilities")
    return caps


Capabilities = Annotated[
    Capability | tuple[Capability, ...],
    AfterValidator(_capabilities),
    Field(description="what the role's object must offer: one capability or a list; 'unused' for none"),
]


class Roles(Model):
    """The four abstract objects and what each must offer."""

    tool: Capabilities
    obj1: Capabilities
    obj2: Capabilities
    place: Capabilities

    def of(self, role: Role) -> tuple[Capability, ...]:
        value = getattr(self, role.value)
        return value if isinstance(value, tuple) else (value,)

    def used(self, role: Role) -> bool:
        return Capability.UNUSED not in self.of(role)


class RelationSpec(NamedTuple):
    """A relation's type and the sensor that decides it, written ``[variable, tactile]``; a third item
    says what T means between two objects: ``[variable, vision, inside]`` (default ``touching``)."""

    type: RelationType
    sensor: Sensor
    contact: Contact = Contact.TOUCHING


class Relations(Model):
    """The six abstract relations, each ``[type, sensor]``."""

    tool_obj1: RelationSpec = Field(alias="tool-obj1")
    tool_obj2: RelationSpec = Field(alias="tool-obj2")
    tool_place: RelationSpec = Field(alias="tool-place")
    obj1_obj2: RelationSpec = Field(alias="obj1-obj2")
    obj1_place: RelationSpec = Field(alias="obj1-place")
    obj2_place: RelationSpec = Field(alias="obj2-place")

    def rows(self) -> tuple[RelationSpec, ...]:
        """The six relations in row order R1..R6."""
        return tuple(getattr(self, name.replace("-", "_")) for name in PAIR_NAMES)


SecRow = Annotated[str, Field(pattern=ROW_PATTERN, description="the row's values, e.g. 'N T T T N'")]


class Sec(Model):
    """The semantic event chain: one row of N / T / A per relation; columns are the states S1..Sm."""

    tool_obj1: SecRow = Field(alias="tool-obj1")
    tool_obj2: SecRow = Field(alias="tool-obj2")
    tool_place: SecRow = Field(alias="tool-place")
    obj1_obj2: SecRow = Field(alias="obj1-obj2")
    obj1_place: SecRow = Field(alias="obj1-place")
    obj2_place: SecRow = Field(alias="obj2-place")

    def rows(self) -> tuple[tuple[RelationValue, ...], ...]:
        """The six rows in order R1..R6, parsed (once: the lint, the machine and ``secrun.sec`` share it)."""
        return self._rows

    def columns(self) -> tuple[tuple[RelationValue, ...], ...]:
        """The columns S1..Sm (the shortest row decides m; lint reports unequal rows)."""
        return self._columns

    @cached_property
    def _rows(self) -> tuple[tuple[RelationValue, ...], ...]:
        return tuple(
            tuple(RelationValue(v) for v in getattr(self, name.replace("-", "_")).split())
            for name in PAIR_NAMES
        )

    @cached_property
    def _columns(self) -> tuple[tuple[RelationValue, ...], ...]:
        return tuple(zip(*self._rows, strict=False))


class Thresholds(Model):
    """How sensor readings become relations."""

    debounce: int = Field(3, ge=1, le=1000, description="samples a new relation value must hold to count")
    contact_margin: float = Field(0.004, gt=0.0, le=0.05, description="vision: touching below this gap [m]")
    touch_force: float = Field(
        0.5, gt=0.0, le=50.0, description="tactile: pad force that counts as touch [N]"
    )
    force: float = Field(2.0, gt=0.0, le=100.0, description="force: wrist force that counts as contact [N]")


class Timing(Model):
    """How long the machine waits."""

    settle: float = Field(
        0.5, ge=0.0, le=10.0, description="after a state's outputs end, time to reach the next column [s]"
    )
    timeout: float = Field(60.0, gt=0.0, le=600.0, description="longest time in any one state [s]")
    timeouts: dict[str, Annotated[float, Field(gt=0.0, le=600.0)]] = Field(
        default_factory=dict, description="per-state overrides, e.g. {S3: 90}"
    )


class Action(Model):
    """One manipulation action: roles, relations, SEC, positions and the Moore outputs of each state."""

    name: str = Field(pattern=_NAME, description="the action's name, also its file stem")
    description: str = Field("", description="what the action does, in plain words")
    grammar: str | None = Field(
        None, description="the seed's sentence: 'the hand puts the cup on the bucket'"
    )
    roles: Roles
    relations: Relations
    sec: Sec
    positions: dict[Annotated[str, Field(pattern=_NAME)], Position] = Field(default_factory=dict)
    states: dict[str, list[OutputItem]] = Field(description="Moore outputs: the primitives run in each state")
    thresholds: Thresholds = Thresholds()
    timing: Timing = Timing()
    retry: int = Field(
        0, ge=0, le=10, description="re-runs of a state's outputs after a postcondition failure"
    )
    type_similar: tuple[Annotated[str, Field(pattern=_NAME)], ...] = Field(
        (),
        description="actions of this folder whose chain this one knowingly repeats (told apart by their "
        "trajectories and forces): lint's type-similar warning is not given for them",
    )

    @property
    def n_states(self) -> int:
        """m: the number of SEC columns, i.e. of machine states."""
        return len(self.sec.columns())

    def outputs(self, state: int) -> tuple[Primitive, ...]:
        """Y(state) for a 1-based state index; the last state's output is empty."""
        return tuple(primitive_of(item) for item in self.states.get(f"S{state}", []))

    def timeout_of(self, state: int) -> float:
        """The timeout of a 1-based state [s]."""
        return self.timing.timeouts.get(f"S{state}", self.timing.timeout)


def state_index(name: str) -> int | None:
    """``"S3"`` -> 3; None when the name is not of the form S<n>."""
    match = _STATE.match(name)
    return int(match.group(1)) if match else None
