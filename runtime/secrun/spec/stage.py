"""What an action runs in, as the walk of :mod:`secrun.spec.working_points` knows it: the objects and where
they stand (as far as that is known), the hand, which object plays each role, and the goal.

Frames: world [m]; yaws about world z [rad].
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from secrun.spec.layout import TABLE_TOP_Z, half_extents
from secrun.spec.robot import RobotDescription
from secrun.spec.scene import ObjectShape, ObjectSpec
from secrun.spec.solids import pieces_of
from secrun.spec.vocabulary import Role

#: The boxes' shapes: their yaw matters for where their sides are.
BOXES = (ObjectShape.BOX, ObjectShape.OPEN_BOX)


@dataclass
class Standing:
    """An object and where it stands, as far as it is known (None: not known, or in the hand).

    Attributes:
        spec: its scene-file model. size: its drawn size [m].
        x, y: its centre, world [m]. yaw: its turn [rad]. bottom: world z of its underside [m].
        on: the object it rests on (its name), if any. inside: content only: the container it fills.
    """

    spec: ObjectSpec
    size: tuple[float, ...]
    x: float | None = None
    y: float | None = None
    yaw: float | None = None
    bottom: float | None = None
    on: str | None = None
    inside: str | None = None

    @property
    def half(self) -> np.ndarray:
        """Half extents of its bounding box [m]."""
        return half_extents(self.spec, self.size)

    def forget(self, slid: bool = False) -> None:
        """Where it stands is no longer known: it was taken, or (``slid``) pushed along what it stands on,
        so that only its height is still known."""
        self.x = self.y = self.yaw = None
        if not slid:
            self.bottom = None


@dataclass
class Hand:
    """The hand as the walk knows it.

    Attributes:
        tool: the held tool's name (its tip is the working point), or None for the bare hand.
        yaw: the TCP's yaw [rad]. half_opening: each pad face's distance from the TCP [m].
        holding: the object the pads hold. grip: the TCP's height above its underside [m].
        turned: the TCP's yaw when it was grasped, and its own yaw then [rad].
        last: the last move's target, its relation and rest point (for what a release leaves where).
        lost: what the hand holds is not known; nothing after is judged.
    """

    tool: str | None = None
    yaw: float | None = 0.0
    half_opening: float | None = 0.0
    holding: str | None = None
    grip: float = 0.0
    turned: tuple[float | None, float | None] = (None, None)
    last: tuple[str, str | None, np.ndarray | None] = ("home", None, None)
    lost: bool = False


@dataclass
class Stage:
    """What one action runs in: the objects by name, which plays each role, the goal (x, y) [m], the robot
    and its hand as the walk knows it (default: at home)."""

    objects: dict[str, Standing]
    bound: dict[Role, str]
    robot: RobotDescription
    hand: Hand
    goal: tuple[float, float] | None = None


def at_home(robot: RobotDescription) -> Hand:
    """The hand of ``robot`` at its home pose, holding nothing."""
    return Hand(yaw=robot.arm.home_yaw, half_opening=robot.gripper.home_opening / 2)


def turned(hand: Hand) -> float | None:
    """The held object's yaw now: it turns with the TCP from where it was grasped (None: not known)."""
    then, own = hand.turned
    if own is None or then is None or hand.yaw is None:
        return None
    return own + hand.yaw - then


def forget(stage: Stage, name: str | None, slid: bool = False) -> None:
    """``name`` was moved where the walk cannot follow (``slid``: pushed along what it stands on, its height
    still known): it, and whatever rests on it, stands unknown."""
    if name is None or name not in stage.objects:
        return
    obj = stage.objects[name]
    if obj.spec.shape is ObjectShape.TABLE:
        return
    obj.forget(slid)
    for other, on in list(stage.objects.items()):
        if on.on == name and other != name and on.x is not None:
            forget(stage, other)


def xy_of(stage: Stage, name: str) -> tuple[float, float] | None:
    """World x, y of the object's centre [m] (content: its container's), None when not known."""
    obj = stage.objects[name]
    if obj.inside is not None:
        return xy_of(stage, obj.inside)
    return (obj.x, obj.y) if obj.x is not None and obj.y is not None else None


def bottom_of(stage: Stage, name: str) -> float | None:
    """World z of the object's underside; content: of the liquid, which starts a floor's thickness above
    its container's bottom (sim/bodies.py add_content)."""
    obj = stage.objects[name]
    if obj.inside is not None:
        container = stage.objects[obj.inside]
        below = bottom_of(stage, obj.inside)
        return below + container.spec.floor_thickness if below is not None else None
    return obj.bottom


def top_of(stage: Stage, name: str) -> float | None:
    """World z of the object's top; content: the liquid's surface, ``fill`` of its container's depth."""
    obj = stage.objects[name]
    bottom = bottom_of(stage, name)
    if bottom is None:
        return None
    if obj.inside is not None:
        container = stage.objects[obj.inside]
        return bottom + obj.spec.fill * (container.size[1] - container.spec.floor_thickness)
    if obj.spec.shape is ObjectShape.TABLE:
        return TABLE_TOP_Z
    return bottom + 2 * float(obj.half[2])


def goal_height(stage: Stage) -> float:
    """World z of the goal point [m]: on the place there (the guide's "on the place at the goal point").
    The run aims at the table top; over a place that is an object (a board), its guarded put-down comes to
    rest on the board's top, which is where the walk puts the goal then."""
    place = stage.bound.get(Role.PLACE)
    obj = stage.objects.get(place) if place is not None else None
    if stage.goal is None or obj is None or obj.x is None or obj.y is None or obj.bottom is None:
        return TABLE_TOP_Z
    yaw = obj.yaw if obj.yaw is not None else 0.0
    goal = np.array(stage.goal)
    if any(p.covers(goal, 0.0) for p in pieces_of(obj.spec, obj.size, obj.x, obj.y, yaw, obj.bottom)):
        top = top_of(stage, place)
        return top if top is not None else TABLE_TOP_Z
    return TABLE_TOP_Z


def place_top(stage: Stage) -> float | None:
    """World z of the place's top [m] (the table's when the place is unbound), None when not known."""
    place = stage.bound.get(Role.PLACE)
    return top_of(stage, place) if place is not None and place in stage.objects else TABLE_TOP_Z


def grasp_yaw(obj: Standing) -> float | None:
    """The TCP yaw that closes the fingers across the object's narrow side (None: its yaw is not known)."""
    if obj.spec.shape not in BOXES:
        return 0.0
    if obj.yaw is None:
        return None
    return obj.yaw - np.pi / 2 if obj.half[0] <= obj.half[1] else obj.yaw


def extent(obj: Standing, direction: np.ndarray) -> float:
    """Distance from the object's centre to its side along a horizontal unit ``direction`` [m]."""
    if obj.spec.shape not in BOXES or obj.yaw is None:
        return float(obj.half[0])
    cos, sin = np.cos(obj.yaw), np.sin(obj.yaw)
    return float(np.abs(direction @ np.array([[cos, -sin], [sin, cos]])) @ obj.half[:2])


__all__ = (
    "BOXES",
    "Hand",
    "Stage",
    "at_home",
    "Standing",
    "bottom_of",
    "extent",
    "forget",
    "goal_height",
    "grasp_yaw",
    "place_top",
    "top_of",
    "turned",
    "xy_of",
)
