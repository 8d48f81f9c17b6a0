"""Where each move of an action takes the hand, and what it brings there, foreseen without physics.

The walk follows an action's outputs state by state, as a run does when every move arrives, and resolves
each move's position as the running primitive will (runtime/secrun/sim/primitives/positions.py) from where
the objects stand by then: the scene's layout at first, then where the action has put them (a cup carried
``onto: goal`` and let go stands on the table at the goal). At each target it names what must not be
inside a solid there (:class:`Body`): the tip of a held tool (its lower face), or the bare hand's TCP, the
lower faces of its pads and the underside of the object the pads hold. Within the outline of the object
the pads close around or hold, the TCP is not judged: it lies there, between the pads, by design.

What only the run can tell is left unjudged, never guessed: where a pushed object ends up (its height is
still known), a position relative to the hand itself (``at: obj1`` while holding obj1: from wherever a
transition cut the last move short), what a grasp holds when no move brought the pads around an object.

Frames: world [m]; yaws about world z [rad].
"""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass

import numpy as np

from secrun.spec.action import Action
from secrun.spec.hand import RELEASE_MARGIN, grasp_height, pad_points, stroke
from secrun.spec.positions import Anchor, Position
from secrun.spec.primitives import Close, Exert, Grasp, Move, Open, Ungrasp
from secrun.spec.scene import OPEN_SHAPES
from secrun.spec.solids import Piece, hull_of, pieces_of, table_piece, underside_points
from secrun.spec.stage import (
    BOXES,
    Stage,
    Standing,
    bottom_of,
    extent,
    forget,
    goal_height,
    grasp_yaw,
    place_top,
    top_of,
    turned,
    xy_of,
)
from secrun.spec.targets import MoveTarget, outputs
from secrun.spec.vocabulary import Capability, Role

#: How a message names the hand's pads.
PADS = "the pads"


@dataclass(frozen=True)
class Body:
    """What the hand brings to a target that must lie in no solid.

    Attributes:
        label: in words (``the spoon's tip``, ``the TCP``, ``the pads``, ``the cup it carries``).
        points: world points on its lower faces [m], one row each.
        pieces: the solids it can meet there (not itself, not what the hand holds).
        carried: the name of the object it is the underside of, when the hand carries it.
        sideways: only going in sideways is judged (into a wall, an object's side): the pads, which may
            be pressed down on what is under them (the arm's joint impedance yields, and the hand rests and
            slides on it: a push of a 2 cm box presses the pads 1 cm into the table and succeeds), while
            the TCP, 2 cm above their ends, is judged itself.
    """

    label: str
    points: np.ndarray
    pieces: tuple[Piece, ...]
    carried: str | None = None
    sideways: bool = False


@dataclass(frozen=True)
class Reach:
    """One move's target and what the hand brings there.

    Attributes:
        target: the move and its position. anchor: the object the position is relative to (its name;
        None for the goal). working: where the working point goes, world [m]. known: its x, y are known
        (else only its height, and its x, y are arbitrary). bodies: what must lie in no solid there.
    """

    target: MoveTarget
    anchor: str | None
    working: np.ndarray
    known: bool
    bodies: tuple[Body, ...]


def walk(action: Action, stage: Stage) -> Iterator[Reach]:
    """Every move's target in the order the action runs them, with what the hand brings there; the
    stage's objects and hand are left as the action leaves them (a task's next step goes on from there)."""
    hand = stage.hand
    depths = _put_in_depths(action, stage)
    for _, _, primitive, target in outputs(action):
        if hand.lost:
            return
        if isinstance(primitive, Move) and target is not None:
            reach = _move(target, stage, depths)
            if reach is not None:
                yield reach
        elif isinstance(primitive, Open | Ungrasp) and hand.tool is not None:
            hand.lost = True  # the held tool is let go: where it and its tip go is the run's to say
        elif isinstance(primitive, Open):
            _release(stage)
            widest = stage.robot.gripper.max_opening
            width = widest if primitive.width is None else min(primitive.width, widest)
            hand.half_opening = width / 2
        elif isinstance(primitive, Close) and hand.holding is None and hand.tool is None:
            hand.half_opening = 0.0
        elif isinstance(primitive, Grasp) and hand.tool is None:
            _grasp(stage, depths)
        elif isinstance(primitive, Ungrasp):
            _release(stage)
        elif isinstance(primitive, Exert) and primitive.direction.value not in ("down", "up"):
            forget(stage, hand.last[1], slid=True)  # pressed sideways: it may have slid


def _put_in_depths(action: Action, stage: Stage) -> dict[str, float]:
    """How deep each container is that the action puts something inside [m], by name: a grasp of anything
    else leaves it hanging that far below the palm, as the running primitive grasps
    (:func:`secrun.spec.hand.grasp_height`; runtime/secrun/sim/primitives/positions.py)."""
    depths = {}
    for position in action.positions.values():
        if position.relation != "inside" or position.anchor is Anchor.GOAL:
            continue
        name = stage.bound.get(Role(position.anchor.value))
        obj = stage.objects.get(name) if name is not None else None
        if name is not None and obj is not None and obj.spec.shape in OPEN_SHAPES:
            depths[name] = 2 * float(obj.half[2]) - obj.spec.floor_thickness
    return depths


def _depth(depths: dict[str, float], name: str) -> float:
    """The deepest of ``depths`` that ``name`` may be put into (not itself) [m]; 0 for none."""
    return max((depth for container, depth in depths.items() if container != name), default=0.0)


def _move(target: MoveTarget, stage: Stage, depths: dict[str, float]) -> Reach | None:
    hand = stage.hand
    if target.builtin:
        hand.yaw, hand.last = stage.robot.arm.home_yaw, ("home", None, None)
        return None
    position = target.position
    if position is None:
        return None
    found = _resolve(position, stage, depths)
    if found is None:
        hand.last = (position.relation, None, None)
        return None
    working, yaw, anchor, rest, known = found
    hand.yaw = yaw
    hand.last = (position.relation, anchor, rest)
    # A grasp's TCP lies inside the object the pads close around, by design (not its pads).
    grasped = anchor if position.relation == "at" and hand.tool is None else None
    destination = None
    if position.relation == "behind" and position.arrived:
        forget(stage, anchor, slid=True)  # pushed toward `toward`: it stops where the push leaves it
        # Aimed as if it could stand where `toward` is: a push toward an object ends on touching it.
        toward = position.toward
        destination = stage.bound.get(Role(toward.value)) if toward not in (None, Anchor.GOAL) else None
    bodies = tuple(_bodies(stage, working, known, grasped, destination))
    return Reach(target, anchor, working, known, bodies)


def _resolve(
    position: Position, stage: Stage, depths: dict[str, float]
) -> tuple[np.ndarray, float | None, str | None, np.ndarray | None, bool] | None:
    """The working point of ``position`` now, the TCP yaw it asks for, the anchor's name, the rest point
    of a put-down, and whether where things stand around it is known (else only its height is); None
    when it cannot be known."""
    hand = stage.hand
    anchor = position.anchor
    obj: Standing | None = None
    name: str | None = None
    if anchor is Anchor.GOAL:
        if stage.goal is None:
            return None
        top = bottom = goal_height(stage)
        point, known = np.array([*stage.goal, top]), True
    else:
        # Relative to the hand, or to what it holds (forgotten once grasped): from wherever the hand is.
        name = stage.bound.get(Role(anchor.value)) if anchor is not Anchor.TOOL else None
        obj = stage.objects.get(name) if name is not None else None
        if obj is None or name is None:
            return None
        low, high = bottom_of(stage, name), top_of(stage, name)
        if low is None or high is None:
            return None
        bottom, top = low, high
        xy = xy_of(stage, name)
        known = xy is not None
        point = np.array([*(xy if xy is not None else (0.0, 0.0)), bottom])
    yaw = hand.yaw
    rest: np.ndarray | None = None
    relation = position.relation
    if relation == "over":
        working = np.array([point[0], point[1], top])
        if hand.tool is None and obj is not None and Capability.GRASPABLE in obj.spec.offers():
            yaw = grasp_yaw(obj)
    elif relation == "at":
        if hand.tool is not None or obj is None:
            working = np.array([point[0], point[1], top])
        else:
            z = grasp_height(stage.robot.hand, top, bottom, _depth(depths, name) if name else 0.0)
            working = np.array([point[0], point[1], z])
            yaw = grasp_yaw(obj)
    elif relation == "behind":
        found = _behind(position, stage, obj, point)
        if found is None:
            return None
        working, yaw, known = found[0], found[1], known and found[2]
    else:
        if relation == "onto":
            rest_z = top
        elif relation == "covering":
            rest_z = place_top(stage)
        elif obj is not None and obj.spec.shape in OPEN_SHAPES:
            rest_z = bottom + obj.spec.floor_thickness
        else:
            return None  # no inside: the binding's not-open says so
        if rest_z is None:
            return None
        rest = np.array([point[0], point[1], rest_z])
        held = hand.holding is not None and hand.tool is None
        working = rest + np.array([0.0, 0.0, hand.grip]) if held else rest.copy()
    working = working + np.array([0.0, 0.0, position.height]) + np.asarray(position.offset)
    if rest is not None and any(position.offset[:2]):
        rest = None  # set down off its anchor: where it comes to rest is the run's to say
    return working, yaw, name, rest, known


def _behind(
    position: Position, stage: Stage, obj: Standing | None, point: np.ndarray
) -> tuple[np.ndarray, float | None, bool] | None:
    """A push's working point (``behind: R, toward: X``), its TCP yaw, and whether its x, y are known."""
    if obj is None or position.toward is None or obj.bottom is None:
        return None
    z = obj.bottom + obj.half[2]
    if position.toward is Anchor.GOAL:
        toward = np.array(stage.goal) if stage.goal is not None else None
    else:
        other = stage.bound.get(Role(position.toward.value))
        xy = xy_of(stage, other) if other is not None else None
        toward = np.array(xy) if xy is not None else None
    if toward is None or obj.x is None or obj.y is None or obj.yaw is None:
        return np.array([point[0], point[1], z]), None, False
    push = toward - np.array([obj.x, obj.y])
    distance = float(np.linalg.norm(push))
    if distance < 1e-6:
        return None
    u = push / distance
    start = toward if position.arrived else np.array([obj.x, obj.y])
    reach = extent(obj, u) + position.gap + stage.robot.gripper.pad_half_width
    return np.append(start - reach * u, z), float(np.arctan2(u[1], u[0])), True


def _bodies(
    stage: Stage, working: np.ndarray, known: bool, grasped: str | None, aim: str | None
) -> Iterator[Body]:
    """What the hand brings to the working point ``working``; with ``known`` False only the table is
    judged (where the objects around stand is not known). ``grasped`` is the object a grasp's pads close
    around, ``aim`` an object the move aims into on purpose (a push's destination): neither is judged."""
    hand = stage.hand
    if hand.tool is not None:
        tool = stage.objects[hand.tool]
        yaw = hand.yaw
        points = _underside(tool, working, yaw) if known and yaw is not None else working[None, :]
        yield Body(f"the {tool.spec.name}'s tip", points, _pieces(stage, known, hand.tool, aim))
        return
    held = stage.objects[hand.holding] if hand.holding is not None else None
    bottom = working - np.array([0.0, 0.0, hand.grip])
    yaw = turned(hand)
    # Within the outline of what the pads close around or hold, the TCP is between them by design (and
    # what that object covers or contains is its business): the pads and what it carries are judged.
    around = _hull(held, bottom, yaw) if held is not None else _standing_hull(stage, grasped)
    if around is None or not around.contains(working):
        yield Body(
            "the TCP between the pads", working[None, :], _pieces(stage, known, hand.holding, grasped, aim)
        )
    if held is not None:
        points = _underside(held, bottom, yaw) if known and yaw is not None else bottom[None, :]
        pieces = _pieces(stage, known, hand.holding, aim)
        yield Body(f"the {held.spec.name} it carries", points, pieces, carried=hand.holding)
    if hand.half_opening is not None and hand.yaw is not None and known:
        pads = pad_points(stage.robot.hand, working, hand.yaw, hand.half_opening)
        yield Body(PADS, pads, _pieces(stage, True, hand.holding, aim), sideways=True)


def _underside(obj: Standing, centre: np.ndarray, yaw: float) -> np.ndarray:
    """Points on the faces of ``obj`` that look down, its underside's centre at ``centre`` [m]."""
    return underside_points(obj.spec, obj.size, float(centre[0]), float(centre[1]), yaw, float(centre[2]))


def _hull(obj: Standing, bottom: np.ndarray, yaw: float | None) -> Piece:
    """The hull of an object whose underside's centre is at ``bottom`` (a round one's yaw does not matter)."""
    turn = yaw if yaw is not None else 0.0
    return hull_of(obj.spec, obj.size, float(bottom[0]), float(bottom[1]), turn, float(bottom[2]))


def _standing_hull(stage: Stage, name: str | None) -> Piece | None:
    """The hull of an object where it stands (None: no object, or where it stands is not known)."""
    obj = stage.objects.get(name) if name is not None else None
    if obj is None or obj.x is None or obj.y is None or obj.bottom is None:
        return None
    return hull_of(obj.spec, obj.size, obj.x, obj.y, obj.yaw or 0.0, obj.bottom)


def _pieces(stage: Stage, known: bool, *besides: str | None) -> tuple[Piece, ...]:
    """The solids: the table, and (when ``known``) every object whose place is known, but ``besides``."""
    out = [table_piece()]
    if not known:
        return tuple(out)
    for name, obj in stage.objects.items():
        if name in besides or name == stage.hand.tool or obj.x is None or obj.y is None:
            continue
        if obj.yaw is None or obj.bottom is None:
            continue
        out += pieces_of(obj.spec, obj.size, obj.x, obj.y, obj.yaw, obj.bottom)
    return tuple(out)


def _grasp(stage: Stage, depths: dict[str, float]) -> None:
    """``grasp``: the pads close on what the last move brought them around (an ``at`` of an object)."""
    hand = stage.hand
    relation, name, _ = hand.last
    obj = stage.objects.get(name) if name is not None else None
    if relation != "at" or obj is None or obj.bottom is None or obj.x is None or obj.yaw is None:
        hand.lost = hand.lost or hand.holding is None
        return
    top = top_of(stage, name)  # type: ignore[arg-type]
    assert top is not None
    depth = _depth(depths, name)  # type: ignore[arg-type]
    hand.holding, hand.grip = name, grasp_height(stage.robot.hand, top, obj.bottom, depth) - obj.bottom
    hand.turned = (hand.yaw, obj.yaw)
    hand.half_opening = extent(obj, stroke(hand.yaw)) if hand.yaw is not None else None
    forget(stage, name)


def _release(stage: Stage) -> None:
    """The pads let go: what they held stands where the last move set it down, if it set it down."""
    hand = stage.hand
    if hand.holding is None:
        return
    held = stage.objects[hand.holding]
    relation, anchor, rest = hand.last
    if relation in ("onto", "inside", "covering") and rest is not None:
        held.x, held.y, held.bottom = float(rest[0]), float(rest[1]), float(rest[2])
        held.yaw = turned(hand)
        if held.yaw is None and held.spec.shape not in BOXES:
            held.yaw = 0.0  # round: its turn does not matter
        held.on = anchor if relation != "covering" else stage.bound.get(Role.PLACE)
    if hand.half_opening is not None:
        hand.half_opening += RELEASE_MARGIN / 2
    hand.holding = None


__all__ = ("PADS", "Body", "Reach", "walk")
