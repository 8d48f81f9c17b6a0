"""Where a scene's objects go: each one's drawn pose and scale, the goal, and the height it rests at.

The scene file gives nominal poses; a ``randomize`` range, drawn with the run's generator, offsets them.
An object that ``rests_on`` another takes its offsets from the one below and stands on its top, except a
cover, which stands over it on the same surface, and an object that fits through the opening of a container
or open box, which stands on its floor (one too wide for the opening sits on the rim). A task's objects go
the same way, keyed by name (:func:`draw_task`, :func:`task_rest_heights`).

Geometry only, no physics: the scene builder places the MuJoCo bodies where this says, and the checks
without physics (``secrun lint``) read the same layout.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from secrun.spec.scene import OPEN_SHAPES, ObjectShape, ObjectSpec, Scene, Variation
from secrun.spec.vocabulary import Role

if TYPE_CHECKING:
    from secrun.spec.task import Task

#: Height of the table top in the world frame [m] (robots/kuka_lwr4/scene.xml); the robot's base plate
#: stands on it.
TABLE_TOP_Z: float = 0.0
#: Clearance a cover needs around the object it stands over [m].
COVER_CLEARANCE = 0.002


@dataclass(frozen=True)
class Placement:
    """An object's drawn pose and scale: the scene file's pose plus the randomised offsets."""

    x: float
    y: float
    yaw: float  # [rad]
    scale: float


def _uniform(rng: np.random.Generator | None, bounds: tuple[float, float] | None, default: float) -> float:
    if rng is None or bounds is None:
        return default
    return float(rng.uniform(bounds[0], bounds[1]))


def draw(scene: Scene, rng: np.random.Generator | None) -> dict[Role, Placement]:
    """The pose and scale of each placed object (nominal without ``rng``), in a fixed draw order."""
    out = {}
    for role, obj in scene.objects.bound().items():
        variation = scene.randomize.of(role.value) or Variation()
        dx = _uniform(rng, variation.x, 0.0)
        dy = _uniform(rng, variation.y, 0.0)
        dyaw = _uniform(rng, variation.yaw, 0.0)
        scale = _uniform(rng, variation.size, 1.0)
        pose = obj.pose
        x, y, yaw = (pose.pos[0], pose.pos[1], pose.yaw) if pose is not None else (0.0, 0.0, 0.0)
        out[role] = Placement(x + dx, y + dy, np.radians(yaw + dyaw), scale)
    for role, obj in scene.objects.bound().items():
        if obj.pose is not None and obj.pose.rests_on is not None:  # offsets from the object below
            below, own = out[obj.pose.rests_on], out[role]
            out[role] = Placement(below.x + own.x, below.y + own.y, own.yaw, own.scale)
    return out


def draw_goal(scene: Scene, rng: np.random.Generator | None) -> np.ndarray | None:
    if scene.goal is None:
        return None
    variation = scene.randomize.goal or Variation()
    return np.array(
        [
            scene.goal[0] + _uniform(rng, variation.x, 0.0),
            scene.goal[1] + _uniform(rng, variation.y, 0.0),
            TABLE_TOP_Z,
        ]
    )


def scaled(obj: ObjectSpec, placement: Placement | None) -> tuple[float, ...]:
    scale = placement.scale if placement is not None else 1.0
    return tuple(v * scale for v in obj.size) if obj.size else ()


def half_extents(obj: ObjectSpec, size: tuple[float, ...]) -> np.ndarray:
    """Half extents of the bounding box in the body frame [m]."""
    if obj.shape in (ObjectShape.BOX, ObjectShape.OPEN_BOX):
        return np.array(size) / 2
    if obj.shape is ObjectShape.SPHERE:
        return np.full(3, size[0] / 2)
    return np.array([size[0] / 2, size[0] / 2, size[1] / 2])


def footprint(obj: ObjectSpec, size: tuple[float, ...], at: Placement) -> np.ndarray:
    """World x, y of points round the object's outline as placed: a box's corners, else 16 on its circle."""
    half = half_extents(obj, size)
    if obj.shape in (ObjectShape.BOX, ObjectShape.OPEN_BOX):
        local = np.array([[sx * half[0], sy * half[1]] for sx in (-1, 1) for sy in (-1, 1)])
    else:
        angle = np.linspace(0.0, 2 * np.pi, 16, endpoint=False)
        local = half[0] * np.column_stack((np.cos(angle), np.sin(angle)))
    c, s = np.cos(at.yaw), np.sin(at.yaw)
    return local @ np.array([[c, s], [-s, c]]) + [at.x, at.y]


def fits_inside(
    obj: ObjectSpec,
    size: tuple[float, ...],
    at: Placement,
    box: ObjectSpec,
    box_size: tuple[float, ...],
    box_at: Placement,
) -> bool:
    """The object's outline, as placed, lies within the opening of the container or open ``box``."""
    points = footprint(obj, size, at) - [box_at.x, box_at.y]
    c, s = np.cos(box_at.yaw), np.sin(box_at.yaw)
    local = points @ np.array([[c, -s], [s, c]])  # into the box's frame
    if box.shape is ObjectShape.OPEN_BOX:
        inner = np.array(box_size[:2]) / 2 - box.wall
        return bool((np.abs(local) <= inner).all())
    return bool((np.hypot(local[:, 0], local[:, 1]) <= box_size[0] / 2 - box.wall).all())


def rest_heights(
    scene: Scene, sizes: dict[Role, tuple[float, ...]], placements: dict[Role, Placement]
) -> dict[Role, float]:
    """World z of each placed object's bottom (:func:`rest_height`), by role.

    Raises:
        SpecError: ``cover-too-small``, located at the cover's size.
    """
    bound = scene.objects.bound()
    out: dict[Role, float] = {}
    for role, obj in bound.items():
        if obj.pose is None:
            continue
        below = obj.pose.rests_on
        under = (bound[below], sizes[below], placements[below]) if below is not None else None
        misfit = cover_misfit(obj, sizes[role], under)
        if misfit:
            raise scene.error(
                ("objects", role.value, "size"), "cover-too-small", f"objects.{role.value}: {misfit}"
            )
        out[role] = rest_height(obj, sizes[role], placements[role], under)
    return out


#: What an object rests on: its model, its drawn size and its placement.
Under = tuple[ObjectSpec, tuple[float, ...], Placement]


def rest_height(obj: ObjectSpec, size: tuple[float, ...], at: Placement, under: Under | None) -> float:
    """World z of a placed object's bottom: the table, the top of what it rests on, or the floor of the
    container or open box it stands in (which stands on the table) when it fits through the opening; a
    cover resting on an object stands over it, on the table."""
    if under is None or obj.shape is ObjectShape.COVER:
        return TABLE_TOP_Z
    below, below_size, below_at = under
    if below.shape in OPEN_SHAPES and fits_inside(obj, size, at, below, below_size, below_at):
        return TABLE_TOP_Z + below.floor_thickness
    return TABLE_TOP_Z + 2 * float(half_extents(below, below_size)[2])


def cover_misfit(obj: ObjectSpec, size: tuple[float, ...], under: Under | None) -> str | None:
    """Why a cover cannot stand over what it rests on (it must clear it all round), or None."""
    if under is None or obj.shape is not ObjectShape.COVER:
        return None
    below, below_size, _ = under
    half = half_extents(below, below_size)
    inner = size[0] / 2 - obj.wall
    inner_height = size[1] - obj.wall
    reach = float(np.hypot(half[0], half[1])) if below.shape is ObjectShape.BOX else float(half[0])
    if inner < reach + COVER_CLEARANCE or inner_height < 2 * half[2] + COVER_CLEARANCE:
        return (
            f"{obj.name} (inside {2 * inner:.3f} m wide, {inner_height:.3f} m high) cannot stand over "
            f"{below.name} ({2 * reach:.3f} m across, {2 * half[2]:.3f} m high)"
        )
    return None


def draw_task(
    task: Task, specs: dict[str, ObjectSpec], rng: np.random.Generator | None
) -> dict[str, Placement]:
    """Each placed object of a task by name: its pose and scale, in file order (nominal without ``rng``)."""
    out: dict[str, Placement] = {}
    for name, entry in task.scene.objects.items():
        if entry.pose is None:
            continue
        variation = task.scene.randomize.get(name) or Variation()
        offsets = [
            float(rng.uniform(*bounds)) if rng is not None and bounds is not None else default
            for bounds, default in (
                (variation.x, 0.0),
                (variation.y, 0.0),
                (variation.yaw, 0.0),
                (variation.size, 1.0),
            )
        ]
        dx, dy, dyaw, scale = offsets
        out[name] = Placement(
            entry.pose.pos[0] + dx, entry.pose.pos[1] + dy, np.radians(entry.pose.yaw + dyaw), scale
        )
    for name, entry in task.scene.objects.items():
        below = entry.pose.rests_on if entry.pose is not None else None
        if below is not None:  # offsets from the object below
            under, own = out[below], out[name]
            out[name] = Placement(under.x + own.x, under.y + own.y, own.yaw, own.scale)
    return out


def task_rest_heights(
    task: Task,
    specs: dict[str, ObjectSpec],
    sizes: dict[str, tuple[float, ...]],
    placements: dict[str, Placement],
) -> dict[str, float]:
    """World z of each placed object's bottom (:func:`rest_height`), by name.

    Raises:
        SpecError: ``cover-too-small``, located at the cover's size in the task file.
    """
    out: dict[str, float] = {}
    for name in placements:
        below = task.scene.objects[name].pose.rests_on
        under = (specs[below], sizes[below], placements[below]) if below is not None else None
        misfit = cover_misfit(specs[name], sizes[name], under)
        if misfit:
            raise task.error(
                ("scene", "objects", name, "size"), "cover-too-small", f"objects.{name}: {misfit}"
            )
        out[name] = rest_height(specs[name], sizes[name], placements[name], under)
    return out


__all__ = (
    "COVER_CLEARANCE",
    "TABLE_TOP_Z",
    "Placement",
    "Under",
    "cover_misfit",
    "draw",
    "draw_goal",
    "draw_task",
    "fits_inside",
    "footprint",
    "half_extents",
    "rest_height",
    "rest_heights",
    "scaled",
    "task_rest_heights",
)
