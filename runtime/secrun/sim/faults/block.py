"""``block``: something stops an expected change — an obstacle in the way, or the object pinned in place.

``how=obstacle`` (the default) puts the scene's obstacle fixture between what moves and the object it
moves toward (``role``), at the moment of onset:

- when the mover is above the object (a hand coming down to grasp, a cup carried onto a bucket, a spoon
  dipping into a bowl), a horizontal slab over the object, a third of the way up the gap, wide enough for
  the whole mover; a cover lowered over the object meets a slab just wider than the object, placed to
  stop it halfway down to the place;
- when it is beside it (a hand about to push), a vertical wall in the middle of the gap.

The mover stops on the obstacle short of the object, so the contact the chain expects never happens. The
obstacle is invisible to the scene camera (it hides nothing) and touches no role, so it changes no
relation by itself. For a liquid the slab covers its container, like a lid.

``how=pin`` holds the object where it stands (a weld to the world): it cannot be lifted or pushed.

What cannot be made is refused: before the run, a pin on what cannot be pinned (the table, the hand, a
fixed object) or a scene without the obstacle; at onset (the run stops there, saying why), an obstacle
with no room between the mover and the object, one that would cut into another object, or the scene's one
obstacle already in the way of another block.

Its cases (:mod:`.suite`), in every expected change: for an arrival, an obstacle between the mover and
what it approaches (a cover set down over an object: over that object), as the approach begins →
``postcondition`` in S_i naming the row; for a departure of the held object (lifted off its support), the
object pinned: the hand lifts without it and loses it → ``unexpected_change`` in S_i on the hand's row.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Literal

import numpy as np

from secrun.exceptions import FaultError
from secrun.fsm import FailureKind
from secrun.sim.faults import stacks
from secrun.sim.faults.base import CannotApply
from secrun.sim.faults.cells import Cell, ChainView, Change
from secrun.sim.faults.generators import CellKind, generates
from secrun.sim.faults.physical import PhysicalFault
from secrun.sim.faults.syntax import register
from secrun.sim.objects import SceneObject
from secrun.spec import PAIRS, RelationValue, Role

#: The slab's thickness, at most [m]; and its least clearance over the object (above the contact margin).
THICKNESS = 0.01
#: How far the obstacle reaches beyond what it must cover, horizontally [m] (a cover: beyond the object).
MARGIN = 0.01
COVER_MARGIN = 0.005
#: The least vertical gap between mover and object for a slab [m]; below it, the mover is beside the object.
LEAST_GAP = 0.012


def _footprint(lo: np.ndarray, hi: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    return lo[:2].copy(), hi[:2].copy()


@register
@dataclass(kw_only=True)
class Block(PhysicalFault):
    """An obstacle in the way, or a pin."""

    name = "block"
    summary = "an expected change stalls: an obstacle between the mover and `role`, or `role` pinned in place"

    role: Role = field(default=Role.OBJ1, metadata={"doc": "the object approached (obstacle) or held (pin)"})
    how: Literal["obstacle", "pin"] = field(default="obstacle", metadata={"doc": "an obstacle, or a pin"})

    def check(self) -> None:
        if self.how == "obstacle" and self.role is Role.TOOL:
            raise FaultError(
                f"fault {self.label!r}: an obstacle goes in the way of what the tool moves toward: "
                "give role=obj1, obj2 or place"
            )

    def bind_targets(self) -> None:
        obj = self.object(self.role)
        if obj.kind == "content":
            container = stacks.container_of(self.world, obj)
            assert container is not None, "a scene's content is in a bound container (checked when built)"
            obj = container
        if self.how == "pin" and not self.fixtures.can_pin(obj):
            what = "the robot's own hand" if obj.kind == "hand" else "fixed in the scene or built in"
            raise self.refuse(f"the {obj.name} ({obj.role.value}) cannot be pinned: it is {what}")
        if self.how == "obstacle" and not self.fixtures.has_obstacle:
            raise self.refuse("this scene was built without the obstacle fixture")
        self._obj = obj

    def apply(self) -> str:
        if self.how == "pin":
            self.fixtures.pin(self._obj)
            return f"{self._obj.name} ({self._obj.role.value}) pinned where it stands"
        if self.fixtures.obstacle_placed:
            raise CannotApply("the scene's one obstacle is already in the way of another block")
        centre, rotation, half = self._obstacle()
        self.fixtures.place_obstacle(centre, rotation, half)
        return (
            f"an obstacle {2 * half[0]:.3f} x {2 * half[1]:.3f} x {2 * half[2]:.3f} m at "
            f"({centre[0]:.3f}, {centre[1]:.3f}, {centre[2]:.3f}) in the way of {self._obj.name}"
        )

    def clear(self) -> None:
        if self.how == "pin":
            self.fixtures.unpin(self._obj)
        else:
            self.fixtures.park_obstacle()

    def _mover(self) -> tuple[SceneObject, bool]:
        """What moves toward the object: the held object, else the tool; and whether it is a cover."""
        held = self.held()
        if held is not None and held is not self._obj:
            return held, held.kind == "cover"
        return self.world.built.objects[Role.TOOL], False

    def _obstacle(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Centre [m], rotation and half extents [m] of the obstacle between the mover and the object."""
        model, data, obj = self.model, self.data, self._obj
        mover, cover = self._mover()
        cover = cover and self.role is not Role.PLACE  # a cover set down on the place lands on its rim
        mover_lo, mover_hi = mover.box(model, data)
        if self.role is Role.PLACE:
            lo, hi = _footprint(mover_lo, mover_hi)  # the place is everywhere: block under the mover
            top = obj.top_z(data)
        else:
            obj_lo, obj_hi = obj.box(model, data)
            lo, hi = _footprint(obj_lo, obj_hi)
            top = float(obj_hi[2])
        if cover:
            underside = mover.top_z(data) - self._wall(mover)  # its ceiling hangs over the object
            lo, hi = lo - COVER_MARGIN, hi + COVER_MARGIN
        else:
            underside = float(mover_lo[2])
            if self.role is not Role.PLACE:
                lo, hi = np.minimum(lo, mover_lo[:2]), np.maximum(hi, mover_hi[:2])
            lo, hi = lo - MARGIN, hi + MARGIN
        gap = underside - top
        if gap >= LEAST_GAP:
            thickness = min(THICKNESS, gap / 3)
            bottom = top + min(gap / 3, 0.02)
            if cover:
                # Halfway down: its rim stays well above the place, so what it would hide stays in view.
                place = self.world.built.objects.get(Role.PLACE)
                floor = place.top_z(data) if place is not None else 0.0
                halfway = underside - (float(mover_lo[2]) - floor) / 2 - thickness
                bottom = max(bottom, min(halfway, underside - thickness - LEAST_GAP / 3))
            centre = np.array([*(lo + hi) / 2, bottom + thickness / 2])
            half = np.array([*(hi - lo) / 2, thickness / 2])
            self._check_clear(centre, half, mover)
            return centre, np.eye(3), half
        return self._wall_between(mover, mover_lo, mover_hi)

    def _check_clear(self, centre: np.ndarray, half: np.ndarray, mover: SceneObject) -> None:
        """The obstacle must not cut into an object (it would fling it away instead of stopping the mover)."""
        for role, other in self.world.built.objects.items():
            if other is mover or other is self._obj or role in (Role.TOOL, Role.PLACE) or not other.geoms:
                continue
            lo, hi = other.box(self.model, self.data)
            if np.all(hi > centre - half) and np.all(lo < centre + half):
                raise CannotApply(f"an obstacle there would cut into the {other.name}")

    def _wall_between(
        self, mover: SceneObject, mover_lo: np.ndarray, mover_hi: np.ndarray
    ) -> tuple[np.ndarray, ...]:
        """A vertical wall in the middle of the horizontal gap between the mover and the object."""
        model, data, obj = self.model, self.data, self._obj
        obj_lo, obj_hi = obj.box(model, data)
        here, there = (obj_lo + obj_hi) / 2, (mover_lo + mover_hi) / 2
        u = there[:2] - here[:2]
        norm = float(np.linalg.norm(u))
        if norm < 1e-6:
            raise CannotApply(f"the {mover.name} is right at the {obj.name}: no room for an obstacle")
        u /= norm
        reach_obj = float(np.abs(u) @ ((obj_hi - obj_lo)[:2] / 2))
        reach_mover = float(np.abs(u) @ ((mover_hi - mover_lo)[:2] / 2))
        gap = norm - reach_obj - reach_mover
        if gap < LEAST_GAP:
            raise CannotApply(
                f"the {mover.name} is {max(gap, 0.0) * 1e3:.0f} mm from the {obj.name}: no room for an "
                "obstacle between them"
            )
        thickness = min(THICKNESS, gap / 3)
        centre_xy = here[:2] + u * (reach_obj + gap / 2)
        bottom = float(min(obj_lo[2], mover_lo[2]))
        top_z = float(max(obj_hi[2], mover_hi[2])) + MARGIN
        width = float(max(np.abs(np.array([-u[1], u[0]])) @ ((obj_hi - obj_lo)[:2] / 2), 0.05)) + 2 * MARGIN
        centre = np.array([*centre_xy, (bottom + top_z) / 2])
        rotation = np.array([[u[0], -u[1], 0.0], [u[1], u[0], 0.0], [0.0, 0.0, 1.0]])
        half = np.array([thickness / 2, width, (top_z - bottom) / 2])
        return centre, rotation, half

    def _wall(self, cover: SceneObject) -> float:
        """A cover's wall (and top) thickness [m], from its geoms."""
        top_geom = cover.geoms[0]
        return float(2 * self.model.geom_size[top_geom, 1])


def _hidden_here(chain: ChainView, state: int, held: str | None) -> list[str]:
    """The objects that become hidden (A) in the transition out of ``state``, but the one held."""
    A = RelationValue.A
    out = []
    for r, pair in enumerate(PAIRS):
        if chain.col(state + 1, r) is A and chain.col(state, r) is not A:
            out += [p.value for p in pair if p.value not in ("tool", "place", held) and p.value not in out]
    return out


@generates(Block, CellKind.CHANGE, order=40)
def block_case(cell: Cell) -> None:
    """An obstacle in the way of an arrival; a pin on a held object that must leave its support."""
    chain, name = cell.chain, cell.name
    change = Change.of(cell)
    held, target, approach, a, b = change.held, change.target, change.approach, change.a, change.b
    covered = _hidden_here(chain, cell.state, held)
    if change.arrival and target == "place" and held is not None and covered:
        target = covered[0]  # a cover set down over an object: the obstacle goes on that object
    if change.arrival and target is not None and approach is not None:
        fault = f"block@{name}:role={target},at={approach}"
        cell.case(
            "block",
            fault,
            cell.expects(FailureKind.POSTCONDITION),
            f"an obstacle between the {change.mover} and the {target}",
            recovery=f"{fault},lasts=retry",
        )
    elif change.hiding:
        cell.skip(
            "block",
            f"{change.words} follows the cover's arrival, which its own block stops; a cover stopped "
            "above the object may hide it all the same",
        )
    elif a == "tool":
        cell.skip(
            "block",
            f"{change.words}: the tool separates by its own motion: nothing in the way or pinned keeps "
            "them in touch (see stall)",
        )
    elif held in (a, b) and change.before in (RelationValue.T, RelationValue.A):
        assert held is not None
        hand_row = chain.tool_row(held)
        cell.case(
            "block",
            f"block@{name}:role={held},how=pin",
            cell.expects(chain.violation(hand_row), hand_row),
            f"the {held} pinned where it stands: the hand moves on and loses it",
        )
    else:
        cell.skip("block", f"{change.words}: nothing moves that could be blocked")


__all__ = ("COVER_MARGIN", "LEAST_GAP", "MARGIN", "THICKNESS", "Block", "block_case")
