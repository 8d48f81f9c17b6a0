"""Abstract positions (seed 002 §II-A.4): points in space defined relative to the roles or the robot.

A position is resolved by the world when the primitive that uses it starts, from the objects' poses
as sensed at that moment; ``goal`` is a point the scene defines on the place.
"""

from __future__ import annotations

from enum import Enum

from pydantic import Field, model_validator

from secrun.spec.base import Model


class Anchor(str, Enum):
    """What a position can be defined relative to."""

    TOOL = "tool"
    OBJ1 = "obj1"
    OBJ2 = "obj2"
    PLACE = "place"
    GOAL = "goal"
    """The scene's goal point on the place (where pick & place or push should bring obj1)."""


#: The keys that say how a position relates to its anchor; a position has exactly one of them.
RELATIONS = ("over", "at", "onto", "beside")

#: Positions every action may use without defining them.
BUILTIN_POSITIONS = ("home",)


class Position(Model):
    """A TCP target relative to one anchor.

    Exactly one of ``over``, ``at``, ``onto``, ``beside`` is given:

    - ``over: R``: straight above the top of R's object by ``height`` [m], gripper pointing down.
    - ``at: R``: at R's grasp / contact point (the object's centre at grasp height), plus ``height``.
    - ``onto: R``: where the held object rests on top of R (for ``goal``: on the place at the goal).
    - ``beside: R``: next to R's object on the side facing away from ``away_from``, ``gap`` [m] from
      its surface, ``height`` [m] above the place: the start of a push toward ``away_from``'s opposite.
    """

    over: Anchor | None = None
    at: Anchor | None = None
    onto: Anchor | None = None
    beside: Anchor | None = None
    height: float = Field(0.0, ge=-0.5, le=1.0, description="offset along world +z [m]")
    offset: tuple[float, float, float] = Field((0.0, 0.0, 0.0), description="offset in world axes [m]")
    away_from: Anchor | None = Field(None, description="beside only: the side of the object to stand on")
    gap: float = Field(0.02, ge=0.0, le=0.3, description="beside only: hand-to-object clearance [m]")

    @model_validator(mode="after")
    def _one_relation(self) -> Position:
        given = [name for name in RELATIONS if getattr(self, name) is not None]
        if len(given) != 1:
            raise ValueError(
                f"a position needs exactly one of {', '.join(RELATIONS)}; got "
                + (", ".join(given) if given else "none")
            )
        if self.away_from is not None and self.beside is None:
            raise ValueError("'away_from' only applies to a 'beside' position")
        return self

    @property
    def relation(self) -> str:
        """Which of over / at / onto / beside this position uses."""
        return next(name for name in RELATIONS if getattr(self, name) is not None)

    @property
    def anchor(self) -> Anchor:
        """The role (or goal) the position is relative to."""
        value = getattr(self, self.relation)
        assert isinstance(value, Anchor)
        return value

    def describe(self) -> str:
        """``over obj1 +0.12 m``: a short phrase for tables and messages."""
        text = f"{self.relation} {self.anchor.value}"
        if self.height:
            text += f" {self.height:+.3g} m"
        return text
