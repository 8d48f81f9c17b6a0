"""The arm and hand primitives of seed 002 §II-B.3, as they are written in a state's output list.

An output item is either a bare name (``open``, ``close``, ``grasp``, ``ungrasp``) or a one-key mapping
(``{move: above_obj1}``, ``{grasp: {force: 25}}``). :func:`primitive_of` turns any item into one of the
primitive models below, which is what the rest of secrun works with.
"""

from __future__ import annotations

from enum import Enum
from typing import Annotated, Any, ClassVar, Literal

from pydantic import BeforeValidator, Discriminator, Field, Tag, model_validator

from secrun.spec.base import Model
from secrun.spec.positions import RELATIONS, Position

#: Every primitive name, in the order the seed lists them.
PRIMITIVE_NAMES = ("move", "exert", "open", "close", "grasp", "ungrasp")


class Shape(str, Enum):
    """The trajectory shape W of a move (seed 002: the DMP's kernel weights encode it)."""

    LINE = "line"
    """Straight, jerk-limited line to the target (ruckig)."""
    CIRCLE = "circle"
    """A horizontal circle of ``amplitude`` radius around the target, start = end (stirring)."""
    SAW = "saw"
    """Back and forth along world x by ``amplitude``, start = end (a cutting stroke)."""
    CHOP = "chop"
    """Down by ``amplitude`` and back up, start = end (a chopping stroke)."""
    DMP = "dmp"
    """A DMP with explicit kernel ``weights``, start = end."""


#: Shapes whose start and end coincide, so they can repeat (seed 002: N > 1 only then).
CLOSED_SHAPES = (Shape.CIRCLE, Shape.SAW, Shape.CHOP, Shape.DMP)


class Direction(str, Enum):
    """A direction in world axes (or toward the scene's goal)."""

    DOWN = "down"
    UP = "up"
    PLUS_X = "+x"
    MINUS_X = "-x"
    PLUS_Y = "+y"
    MINUS_Y = "-y"
    TOWARD_GOAL = "toward_goal"


class Transit(str, Enum):
    """How a move gets from where the hand is to its target."""

    CLEAR = "clear"
    """Straight when nothing stands near the straight line; else up to a height that clears what stands in
    the way (and what the hand holds), across, and straight down onto the target."""
    DIRECT = "direct"
    """The straight line, whatever stands beside it."""


class Move(Model):
    """``move(p_des, P)``: the TCP to a position along a trajectory with parameters P = (W, T, N)."""

    kind: ClassVar[str] = "move"
    to: str | Position = Field(
        description="a position name (from `positions:` or `home`) or an inline position"
    )
    shape: Shape = Field(Shape.LINE, description="trajectory shape W")
    duration: float | None = Field(None, gt=0.0, le=120.0, description="T: duration of one repetition [s]")
    repetitions: int = Field(1, ge=1, le=50, description="N: how often the shape is repeated")
    amplitude: float | None = Field(
        None,
        gt=0.0,
        le=0.3,
        description="size of the shape [m] (circle radius, stroke length); "
        "a circle defaults to the container's inner radius minus a margin",
    )
    weights: tuple[tuple[float, ...], tuple[float, ...], tuple[float, ...]] | None = Field(
        None, description="shape dmp only: kernel weights, one row per world axis x, y, z"
    )
    speed: float | None = Field(None, gt=0.0, le=1.0, description="maximum TCP speed [m/s]")
    transit: Transit = Field(
        Transit.CLEAR,
        description="clear: over what stands in the way (up, across, down) when the straight line would "
        "sweep through it; direct: the straight line",
    )

    @model_validator(mode="before")
    @classmethod
    def _inline_position(cls, data: Any) -> Any:
        # `{move: {over: obj1, height: 0.1}}` is shorthand for `{move: {to: {over: obj1, height: 0.1}}}`.
        if isinstance(data, str):
            return {"to": data}
        if isinstance(data, dict) and "to" not in data and any(k in data for k in RELATIONS):
            return {"to": data}
        return data

    @property
    def label(self) -> str:
        target = self.to if isinstance(self.to, str) else self.to.describe()
        extra = "" if self.shape is Shape.LINE else f", {self.shape.value}"
        if self.repetitions > 1:
            extra += f" x{self.repetitions}"
        return f"move({target}{extra})"


class Motion(Model):
    """The motion an ``exert`` performs in the directions free of force control."""

    shape: Shape = Shape.LINE
    amplitude: float = Field(0.0, ge=0.0, le=0.3, description="size of the shape [m]")
    repetitions: int = Field(1, ge=1, le=50)
    weights: tuple[tuple[float, ...], tuple[float, ...], tuple[float, ...]] | None = None


class Exert(Model):
    """``exert(f_des, P)``: parallel force/position control with a guarded approach."""

    kind: ClassVar[str] = "exert"
    force: float = Field(gt=0.0, le=60.0, description="desired contact force [N]")
    direction: Direction = Field(Direction.DOWN, description="the force-controlled direction")
    duration: float = Field(1.0, gt=0.0, le=60.0, description="time spent exerting once in contact [s]")
    motion: Motion | None = Field(None, description="motion in the free directions while exerting")
    approach_speed: float = Field(0.02, gt=0.0, le=0.1, description="guarded approach speed [m/s]")

    @property
    def label(self) -> str:
        motion = f", {self.motion.shape.value}" if self.motion and self.motion.shape is not Shape.LINE else ""
        return f"exert({self.force:g} N {self.direction.value}{motion})"


class Open(Model):
    """Open the hand (no object involved)."""

    kind: ClassVar[str] = "open"
    width: float | None = Field(
        None, gt=0.0, le=0.2, description="opening between the pads [m]; default: full"
    )

    @property
    def label(self) -> str:
        return "open"


class Close(Model):
    """Close the hand on nothing (shape a pushing or poking hand)."""

    kind: ClassVar[str] = "close"

    @property
    def label(self) -> str:
        return "close"


class Grasp(Model):
    """Close on an object until both pads touch it, then hold a grip force (confirmed by touch)."""

    kind: ClassVar[str] = "grasp"
    force: float = Field(25.0, gt=0.0, le=80.0, description="grip force to hold [N]")

    @property
    def label(self) -> str:
        return "grasp"


class Ungrasp(Model):
    """Open until both pads have released the object (confirmed by touch)."""

    kind: ClassVar[str] = "ungrasp"

    @property
    def label(self) -> str:
        return "ungrasp"


Primitive = Move | Exert | Open | Close | Grasp | Ungrasp

_BY_NAME: dict[str, type[Primitive]] = {m.kind: m for m in (Move, Exert, Open, Close, Grasp, Ungrasp)}


def _as_is(value: Any) -> Any:
    return value


class MoveItem(Model):
    # Move's own validator expands the shorthands; the schema must accept them too, or editors and plain
    # jsonschema would reject `{move: above_obj1}` and `{move: {over: obj1}}`, which secrun accepts.
    move: Annotated[Move, BeforeValidator(_as_is, json_schema_input_type=str | Move | Position)]


class ExertItem(Model):
    exert: Exert


class OpenItem(Model):
    open: Open = Open()


class CloseItem(Model):
    close: Close = Close()


class GraspItem(Model):
    grasp: Grasp = Grasp()


class UngraspItem(Model):
    ungrasp: Ungrasp = Ungrasp()


BareName = Literal["open", "close", "grasp", "ungrasp"]


def _item_tag(value: Any) -> str | None:
    """Which kind of output item ``value`` is; None makes pydantic report an unknown primitive."""
    if isinstance(value, str):
        return "bare" if value in ("open", "close", "grasp", "ungrasp") else None
    if isinstance(value, dict) and len(value) == 1:
        name = next(iter(value))
        return name if name in _BY_NAME else None
    if isinstance(value, Model):
        return next(iter(type(value).model_fields))
    return None


OutputItem = Annotated[
    Annotated[BareName, Tag("bare")]
    | Annotated[MoveItem, Tag("move")]
    | Annotated[ExertItem, Tag("exert")]
    | Annotated[OpenItem, Tag("open")]
    | Annotated[CloseItem, Tag("close")]
    | Annotated[GraspItem, Tag("grasp")]
    | Annotated[UngraspItem, Tag("ungrasp")],
    Discriminator(
        _item_tag,
        custom_error_type="unknown_primitive",
        custom_error_message="unknown primitive",
    ),
]


def primitive_of(item: str | Model) -> Primitive:
    """The primitive an output item stands for: ``"grasp"`` -> ``Grasp()``, ``MoveItem`` -> its ``Move``."""
    if isinstance(item, str):
        return _BY_NAME[item]()
    value = getattr(item, next(iter(type(item).model_fields)))
    assert isinstance(value, Move | Exert | Open | Close | Grasp | Ungrasp)
    return value
