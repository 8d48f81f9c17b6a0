"""Where a move goes between its start and its target: straight, or over what stands in the way.

A transition cuts the running outputs short (seed 002's Moore machine moves on the moment the relations
change), so a move often starts wherever the last one was left: a cup lifted 1 cm off the table, a cover
just put down. Flown straight from there to its target, what the hand carries can sweep through what
stands between. A move with ``transit: clear`` (the default) therefore checks the straight line first: when
the hand and what it holds, swept along it, come within CLEARANCE of any other object's box, it goes up
instead to a height that clears everything under the path, across, and straight down onto the target — the
way a person carries a cup over a bucket. The object the target is relative to counts as in the way only
when the target lies above it (a cup put *onto* a bucket must not meet the bucket's side on the way; a
hand pushing a box or closing around it must reach it); a target *inside* a container or open box is always
reached straight down through its opening. ``transit: direct`` keeps the straight line.
"""

from __future__ import annotations

import numpy as np

from secrun.sim.objects import SceneObject
from secrun.sim.primitives.base import PrimitiveContext
from secrun.sim.primitives.positions import held_object, held_tool
from secrun.spec import Role

#: How far what moves keeps from what stands in the way [m].
CLEARANCE = 0.03
#: Samples along the straight line where the swept volume is checked.
SAMPLES = 25


def _mover_box(ctx: PrimitiveContext, tcp: np.ndarray) -> tuple[np.ndarray, float]:
    """Horizontal half extents [m] of what moves with the TCP, and how far below the TCP it reaches [m]."""
    hand = ctx.robot.description.gripper  # the open hand's outline about the TCP, and its fingertips' depth
    half, below = np.array(hand.footprint), hand.pad_below_tcp
    for carried in (held_object(ctx), held_tool(ctx)):
        if carried is None:
            continue
        lo, hi = carried.box(ctx.model, ctx.data)
        half = np.maximum(half, np.maximum(np.abs(lo[:2] - tcp[:2]), np.abs(hi[:2] - tcp[:2])))
        below = max(below, float(tcp[2] - lo[2]))
    return half, below


def _obstacles(
    ctx: PrimitiveContext, anchor: SceneObject | None, over_anchor: bool, toward: SceneObject | None
) -> list[SceneObject]:
    """What a move must not sweep through: every object but the hand, the place, what the hand holds and
    what a push drives the object toward; the target's own object only when the target lies above it."""
    carried = {id(o) for o in (held_object(ctx), held_tool(ctx), toward) if o is not None}
    return [
        obj
        for role, obj in ctx.objects.items()
        if role not in (Role.TOOL, Role.PLACE)
        and obj.geoms
        and id(obj) not in carried
        and (obj is not anchor or over_anchor)
    ]


def waypoints(
    ctx: PrimitiveContext,
    start: np.ndarray,
    target: np.ndarray,
    anchor: SceneObject | None,
    *,
    inside: bool = False,
    toward: SceneObject | None = None,
) -> list[np.ndarray]:
    """The TCP positions a ``transit: clear`` move passes through, start and target included [m].

    Args:
        ctx: the running world. start, target: the TCP now and at the end [m].
        anchor: the object the target is relative to, or None. inside: the target is inside ``anchor``.
        toward: the object a ``behind`` position pushes ``anchor`` toward (a push may reach it).
    """
    half, below = _mover_box(ctx, start)
    over_anchor = anchor is not None and target[2] - below >= anchor.top_z(ctx.data) - CLEARANCE / 6
    low = np.array([0.0, 0.0, below])
    boxes = [
        box
        for obj in _obstacles(ctx, anchor, over_anchor or inside, toward)
        # A spoon stirring in its bowl stays in it: the bowl is not in its way. (What leaves a box, a cube
        # taken out of one, must rise out of it first.)
        if not (_within(box := obj.box(ctx.model, ctx.data), start - low) and _within(box, target - low))
    ]
    if not boxes:
        return [start, target]
    lows = np.array([lo for lo, _ in boxes])
    highs = np.array([hi for _, hi in boxes])
    line = start + np.linspace(0.0, 1.0, SAMPLES)[:, None] * (target - start)
    above_opening = inside and anchor is not None and _above(ctx, anchor, start, below)
    if above_opening or not (inside or _sweeps(line, half, below, lows, highs)):
        return [start, target]
    # Up to a height that clears every object under the path (start and target footprints included).
    corridor = np.vstack((line[:, :2] - half, line[:, :2] + half))
    lo_xy, hi_xy = corridor.min(0) - CLEARANCE, corridor.max(0) + CLEARANCE
    under = ((highs[:, :2] >= lo_xy) & (lows[:, :2] <= hi_xy)).all(1)
    top = float(highs[under, 2].max()) if under.any() else -np.inf
    height = max(start[2], target[2], top + CLEARANCE + below)
    points = [start]
    for point in (np.array([start[0], start[1], height]), np.array([target[0], target[1], height]), target):
        if np.linalg.norm(point - points[-1]) > 1e-4:
            points.append(point)
    return points


def _within(box: tuple[np.ndarray, np.ndarray], point: np.ndarray) -> bool:
    """Whether the lowest point of what moves is inside an object's box already (a spoon in a bowl)."""
    lo, hi = box
    return bool((lo <= point).all() and (point <= hi).all())


def _above(ctx: PrimitiveContext, container: SceneObject, tcp: np.ndarray, below: float) -> bool:
    """Whether what moves is right over the container's opening now, clear of its rim."""
    local = container.rotation(ctx.data).T @ (tcp - container.position(ctx.data))
    opening = container.opening if container.opening is not None else np.zeros(2)
    within = bool((np.abs(local[:2]) <= opening).all())
    return within and tcp[2] - below >= container.top_z(ctx.data)


def _sweeps(line: np.ndarray, half: np.ndarray, below: float, lows: np.ndarray, highs: np.ndarray) -> bool:
    """Whether the mover's box, swept along ``line``, comes within CLEARANCE of any obstacle's box."""
    for point in line:
        lo = np.array([*(point[:2] - half), point[2] - below]) - CLEARANCE
        hi = np.array([*(point[:2] + half), point[2]]) + CLEARANCE
        if ((highs >= lo) & (lows <= hi)).all(1).any():
            return True
    return False


__all__ = ("CLEARANCE", "SAMPLES", "waypoints")
