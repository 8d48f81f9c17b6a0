"""Abstract positions (seed 002 §II-A.4) resolved into TCP target poses from the scene's current state.

A spec :class:`~secrun.spec.Position` names a point for the *working point*: the TCP of the hand, or the tip
of a tool the hand holds. :func:`resolve` computes that point from the objects' poses at the moment the
primitive starts, then turns it into the TCP pose that puts the working point there (for a held tool the
tip's offset from the TCP, measured now, is subtracted). The gripper always points down; its yaw is chosen
so that the fingers close across an object's narrow side (grasps) or so that the closed fingers' wide face
pushes (``behind``), and otherwise the current yaw is kept so a held object does not turn.

Frames: world. Rotations are 3×3 matrices whose columns are the TCP axes (z = approach, y = finger stroke).
"""

from __future__ import annotations

from dataclasses import dataclass

import mujoco
import numpy as np

from secrun.exceptions import PrimitiveError
from secrun.sim.ik import tcp_down
from secrun.sim.objects import SceneObject
from secrun.sim.primitives.base import PrimitiveContext
from secrun.sim.robot import TABLE_TOP_Z
from secrun.spec import Anchor, Capability, Position, Role
from secrun.spec.hand import grasp_height


@dataclass(frozen=True)
class Target:
    """A resolved TCP target.

    Attributes:
        pos: TCP position in the world [m].
        rot: TCP rotation (columns = TCP axes in world axes).
        what: the position in words, for messages (``over obj1 +0.1 m``).
        anchor: the scene object the position is relative to, if any (a stir's container radius).
    """

    pos: np.ndarray
    rot: np.ndarray
    what: str
    anchor: SceneObject | None = None


def yaw_of(rot: np.ndarray) -> float:
    """The yaw [rad] of a downward TCP rotation, i.e. ``tcp_down(yaw_of(rot))`` ≈ ``rot``."""
    return float(np.arctan2(-rot[0, 1], rot[1, 1]))


def nearest_yaw(yaw: float, reference: float) -> float:
    """``yaw`` or ``yaw ± π`` (the gripper is symmetric): whichever turns least from ``reference``."""
    best = min((yaw, yaw + np.pi, yaw - np.pi), key=lambda y: abs(np.angle(np.exp(1j * (y - reference)))))
    return float(np.angle(np.exp(1j * best)))


def grasp_yaw(obj: SceneObject, data: mujoco.MjData) -> float:
    """The TCP yaw [rad] that closes the fingers across the object's narrow horizontal side."""
    if obj.shape != "box":
        return 0.0  # round: any yaw closes across it; keep the home yaw
    rot = obj.rotation(data)
    psi = float(np.arctan2(rot[1, 0], rot[0, 0]))
    # tcp_down(yaw) strokes along (-sin yaw, cos yaw): body x at yaw = psi - π/2, body y at yaw = psi.
    return psi - np.pi / 2 if obj.half_size[0] <= obj.half_size[1] else psi


def horizontal_extent(obj: SceneObject, data: mujoco.MjData, direction: np.ndarray) -> float:
    """Distance [m] from the object's centre to its surface along a horizontal unit ``direction``."""
    if obj.shape in ("cylinder", "sphere"):
        return float(obj.half_size[0])
    rot = obj.rotation(data)
    return float(np.abs(direction @ rot[:2, :2]) @ obj.half_size[:2])


def extent_along(obj: SceneObject, data: mujoco.MjData, direction: np.ndarray) -> float:
    """Distance [m] from the object's centre to its bounding-box surface along a unit ``direction``."""
    return float(np.abs(direction @ obj.rotation(data)) @ obj.half_size)


def held_object(ctx: PrimitiveContext) -> SceneObject | None:
    """The scene object (not the place, not the hand) touching both fingers now: the one the hand holds."""
    data, model = ctx.data, ctx.model
    pairs = model.geom_bodyid[data.contact.geom[: data.ncon]]
    if not len(pairs):
        return None
    left, right = ctx.robot.left_bodies, ctx.robot.right_bodies  # an object touching both sides is held
    for role, obj in ctx.objects.items():
        if role is Role.PLACE or Capability.HAND in obj.capabilities:
            continue
        other = np.where(
            pairs[:, 0] == obj.body, pairs[:, 1], np.where(pairs[:, 1] == obj.body, pairs[:, 0], -1)
        )
        if np.isin(other, left).any() and np.isin(other, right).any():
            return obj
    return None


def held_tool(ctx: PrimitiveContext) -> SceneObject | None:
    """The tool the hand holds (knife, spoon), whose tip is then the working point; None for a bare hand."""
    tool = ctx.objects.get(Role.TOOL)
    if tool is not None and (tool.held or Capability.HELD_TOOL in tool.capabilities):
        return tool
    return None


def tool_tip_offset(ctx: PrimitiveContext, tool: SceneObject) -> np.ndarray:
    """The held tool's tip in the TCP frame [m], measured now: its farthest point along the approach axis."""
    tcp_pos, tcp_rot = ctx.robot.tcp_pose(ctx.data)
    approach = tcp_rot[:, 2]
    tip = tool.position(ctx.data) + approach * extent_along(tool, ctx.data, approach)
    return tcp_rot.T @ (tip - tcp_pos)


def _place_top(ctx: PrimitiveContext) -> float:
    place = ctx.objects.get(Role.PLACE)
    return place.top_z(ctx.data) if place is not None else TABLE_TOP_Z


def _lookup(
    ctx: PrimitiveContext, anchor: Anchor, label: str, what: str
) -> tuple[np.ndarray, SceneObject | None]:
    """The anchor's reference point (object centre, or the goal) and its object (None for the goal)."""
    if anchor is Anchor.GOAL:
        if ctx.goal is None:
            raise PrimitiveError(label, f"position {what}: the scene defines no goal point", target=what)
        return np.asarray(ctx.goal, dtype=float), None
    role = Role(anchor.value)
    obj = ctx.objects.get(role)
    if obj is None:
        bound = ", ".join(r.value for r in ctx.objects) or "none"
        raise PrimitiveError(
            label,
            f"position {what}: role {role.value} is not bound in this scene (bound: {bound})",
            target=what,
        )
    return obj.position(ctx.data), obj


def _depth_to_put_in(ctx: PrimitiveContext, obj: SceneObject) -> float:
    """How deep the deepest container is that the action puts something inside (0: none) [m]: a grasp of
    ``obj`` leaves it hanging that far below the palm (:func:`secrun.spec.hand.grasp_height`)."""
    depth = 0.0
    for position in ctx.positions.values():
        if position.relation != "inside" or position.anchor is Anchor.GOAL:
            continue
        container = ctx.objects.get(Role(position.anchor.value))
        if container is not None and container is not obj and container.opening is not None:
            depth = max(depth, container.top_z(ctx.data) - container.floor_z(ctx.data))
    return depth


def _top(ctx: PrimitiveContext, point: np.ndarray, obj: SceneObject | None) -> float:
    return obj.top_z(ctx.data) if obj is not None else float(point[2])


def resolve(position: Position | str, ctx: PrimitiveContext, label: str = "move") -> Target:
    """The TCP pose that puts the working point at ``position``, from the scene as it is now.

    Args:
        position: a spec position, a name from ``ctx.positions``, or ``"home"``.
        ctx: the running world's context.
        label: the primitive asking, for messages.

    Raises:
        PrimitiveError: an unknown position name, an unbound role, or no goal in the scene (named).
    """
    if isinstance(position, str):
        if position == "home":
            home = np.asarray(ctx.home_tcp)
            return Target(home[:3, 3].copy(), home[:3, :3].copy(), "home")
        if position not in ctx.positions:
            known = ", ".join(["home", *ctx.positions])
            raise PrimitiveError(label, f"unknown position {position!r} (known: {known})", target=position)
        return _resolve(ctx.positions[position], ctx, label, position)
    return _resolve(position, ctx, label, position.describe())


def _resolve(position: Position, ctx: PrimitiveContext, label: str, what: str) -> Target:
    data = ctx.data
    tcp_pos, tcp_rot = ctx.robot.tcp_pose(data)
    yaw_now = yaw_of(tcp_rot)
    point, obj = _lookup(ctx, position.anchor, label, what)
    tool = held_tool(ctx)
    held = held_object(ctx)
    relation = position.relation
    yaw = yaw_now

    if relation == "over":
        working = np.array([point[0], point[1], _top(ctx, point, obj)])
        if tool is None and obj is not None and Capability.GRASPABLE in obj.capabilities:
            yaw = grasp_yaw(obj, data)
    elif relation == "at":
        if obj is not None and held is obj and tool is None:
            working = tcp_pos.copy()  # the hand holds it: its grasp point is where the hand is
        elif tool is not None or obj is None:
            working = np.array([point[0], point[1], _top(ctx, point, obj)])
        else:
            hand = ctx.robot.description.gripper
            z = grasp_height(hand, obj.top_z(data), obj.bottom_z(data), _depth_to_put_in(ctx, obj))
            working = np.array([point[0], point[1], z])
            yaw = grasp_yaw(obj, data)
    elif relation in ("onto", "covering", "inside"):
        if relation == "onto":
            rest_z = _top(ctx, point, obj)
        elif relation == "covering":
            rest_z = _place_top(ctx)
        elif obj is not None and obj.opening is not None:
            rest_z = obj.floor_z(data)  # inside: on the container's floor
        else:
            name = obj.name if obj is not None else position.anchor.value
            raise PrimitiveError(
                label,
                f"position {what}: {name} is not a container or open box: it has no inside",
                target=what,
            )
        rest = np.array([point[0], point[1], rest_z])
        if held is not None and held is not tool:
            bottom = held.position(data)
            bottom[2] = held.bottom_z(data)
            working = rest + (tcp_pos - bottom)  # the held object's bottom centre onto the rest point
        else:
            working = rest
    else:
        working, yaw = _behind(position, ctx, point, obj, label, what)

    working = working + np.array([0.0, 0.0, position.height]) + np.asarray(position.offset)
    if ctx.pose_noise > 0.0 and obj is not None:
        working = working + ctx.rng.normal(0.0, ctx.pose_noise, 3)  # the object's pose as vision estimates it
    rot = tcp_down(nearest_yaw(yaw, yaw_now))
    pos = working - rot @ tool_tip_offset(ctx, tool) if tool is not None else working
    return Target(pos, rot, what, obj)


def _behind(
    position: Position,
    ctx: PrimitiveContext,
    point: np.ndarray,
    obj: SceneObject | None,
    label: str,
    what: str,
) -> tuple[np.ndarray, float]:
    """The working point and TCP yaw [rad] of a ``behind`` position: where a push toward ``toward`` starts."""
    assert position.toward is not None, "spec validation requires toward with behind"
    if obj is None:
        raise PrimitiveError(
            label, f"position {what}: behind needs an object, not the goal point", target=what
        )
    toward, _ = _lookup(ctx, position.toward, label, what)
    push = toward[:2] - point[:2]
    distance = float(np.linalg.norm(push))
    if distance < 1e-6:
        raise PrimitiveError(
            label, f"position {what}: {obj.role.value} already stands at {position.toward.value}", target=what
        )
    u = push / distance
    start = toward[:2] if position.arrived else point[:2]
    # The closed fingers' half thickness along the TCP x axis: a push's contact face.
    finger = ctx.robot.description.gripper.pad_half_width
    reach = horizontal_extent(obj, ctx.data, u) + position.gap + finger
    working = np.append(start - reach * u, obj.bottom_z(ctx.data) + obj.half_size[2])
    # tcp x along the push: the closed fingers' wide face (both fingers side by side) leads.
    return working, float(np.arctan2(u[1], u[0]))
