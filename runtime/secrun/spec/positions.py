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
RELATIONS = ("over", "at", "onto", "covering", "behind", "inside")

#: Positions every action may use without defining them.
BUILTIN_POSITIONS = ("home",)


class Position(Model):
    """A target for the tool's working point (the TCP of the hand, the tip of a held tool).

    Exactly one of ``over``, ``at``, ``onto``, ``covering``, ``behind``, ``inside`` is given; the gripper
    points down.

    - ``over: R``: straight above the top of R's object by ``height`` [m].
    - ``at: R``: at R's grasp / contact point (the hand: where the pads close on R's upper part; a held
      tool: its tip on R's top), plus ``height``.
    - ``onto: R``: where the held object rests on top of R, plus ``height`` (for ``goal``: on the place at
      the goal point; with nothing held, the working point on R's top).
    - ``covering: R``: where a held cover rests on the place centred over R, plus ``height``.
    - ``behind: R, toward: X``: beside R on the far side from X, ``gap`` [m] from its surface, at half
      R's height (+ ``height``): from there, moving toward X pushes R toward X. With ``arrived: true``,
      the same point once R would stand at X (the end of the push).
    - ``inside: R``: where the held object stands on the floor of R's container or open box, centred (with
      nothing held, the working point on that floor), plus ``height``; reached straight down from above
      the opening.
    """

    over: Anchor | None = None
    at: Anchor | None = None
    onto: Anchor | None = None
    covering: Anchor | None = None
    behind: Anchor | None = None
    inside: Anchor | None = None
    height: float = Field(0.0, ge=-0.5, le=1.0, description="offset along world +z [m]")
    offset: tuple[float, float, float] = Field((0.0, 0.0, 0.0), description="offset in world axes [m]")
    toward: Anchor | None = Field(None, description="behind only: the direction a push from here goes")
    gap: float = Field(0.02, ge=0.0, le=0.3, description="behind only: working point to object surface [m]")
    arrived: bool = Field(False, description="behind only: the point once the object stands at `toward`")

    @model_validator(mode="after")
    def _one_relation(self) -> Position:
        given = [name for name in RELATIONS if getattr(self, name) is not None]
        if len(given) != 1:
            raise ValueError(
                f"a position needs exactly one of {', '.join(RELATIONS)}; got "
                + (", ".join(given) if given else "none")
            )
        if self.behind is None and (self.toward is not None or self.arrived):
            raise ValueError("'toward' and 'arrived' only apply to a 'behind' position")
        if self.behind is not None and self.toward is None:
            raise ValueError("a 'behind' position needs 'toward': the direction of the push")
        if self.behind is not None and self.toward == self.behind:
            raise ValueError("'behind' and 'toward' must name different anchors")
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
