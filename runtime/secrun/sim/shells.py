"""The thin-walled shapes of a scene: covers and containers (twelve wall segments round a top or a floor)
and open boxes (four walls round a floor), built into an ``MjSpec`` body; and their geoms' names, which a
scene must leave free.
"""

from __future__ import annotations

import mujoco
import numpy as np

from secrun.spec.scene import OPEN_SHAPES, ObjectShape, ObjectSpec

GEOM = mujoco.mjtGeom
#: Shapes made of thin walls (and a top or floor).
SHELL_SHAPES = (ObjectShape.COVER, *OPEN_SHAPES)

#: Wall segments of a cover or container (a 12-gon is round enough for a pad or a spoon).
WALL_SEGMENTS = 12
#: Strips the top (or floor) of a cover or container is made of: one from each wall segment to the one
#: opposite, which together fill the inside of the twelve walls exactly (a disc would leave the twelve
#: inner corners open).
CAP_STRIPS = WALL_SEGMENTS // 2


def yaw_quat(yaw: float) -> list[float]:
    """The quaternion (w, x, y, z) of a turn by ``yaw`` [rad] about the vertical."""
    return [float(np.cos(yaw / 2)), 0.0, 0.0, float(np.sin(yaw / 2))]


def shell_names(name: str, closed_top: bool) -> list[str]:
    """The geom names of a cover's or container's shell: the :data:`CAP_STRIPS` strips of its top (or
    floor), ``<name>_top`` (``_floor``) then ``<name>_top_1`` ..., then its wall segments."""
    cap = f"{name}_{'top' if closed_top else 'floor'}"
    strips = [cap] + [f"{cap}_{k}" for k in range(1, CAP_STRIPS)]
    return strips + [f"{name}_wall_{i}" for i in range(WALL_SEGMENTS)]


def shell(
    body: mujoco.MjsBody, obj: ObjectSpec, size: tuple[float, ...], attrs: dict, closed_top: bool
) -> list[mujoco.MjsGeom]:
    """A thin-walled cylinder (cover: closed top, container: closed bottom) centred on the body origin.

    The walls run the full height; the top (or floor) fills the inside of the walls, flush with their ends:
    :data:`CAP_STRIPS` boxes, each from one wall segment's inner face to the opposite one's and as wide as
    the segment's inner face (the union is the twelve-sided inside exactly). It never stands out past the
    walls' flat faces, where a pad gripping the wall would hang the object on that lip instead of holding it
    by friction; and it has no holes at the inner corners, where an object on the floor would stand over
    the table with nothing between. ``attrs``: every geom's other attributes (group, contact parameters).
    """
    radius, half_h, wall = size[0] / 2, size[1] / 2, obj.wall
    cap = wall if closed_top else obj.floor_thickness
    cap_z = half_h - cap / 2 if closed_top else -half_h + cap / 2
    names = shell_names(obj.name, closed_top)
    strip_names, wall_names = names[:CAP_STRIPS], names[CAP_STRIPS:]
    inner = radius - wall  # the inner faces' distance from the axis
    geoms = [
        body.add_geom(
            name=strip_name,
            type=GEOM.mjGEOM_BOX,
            size=[inner, inner * np.tan(np.pi / WALL_SEGMENTS), cap / 2],
            pos=[0, 0, cap_z],
            quat=yaw_quat(2 * np.pi * k / WALL_SEGMENTS),
            **attrs,
        )
        for k, strip_name in enumerate(strip_names)
    ]
    half_width = radius * np.tan(np.pi / WALL_SEGMENTS)
    for i, wall_name in enumerate(wall_names):
        angle = 2 * np.pi * i / WALL_SEGMENTS
        r = radius - wall / 2
        geoms.append(
            body.add_geom(
                name=wall_name,
                type=GEOM.mjGEOM_BOX,
                size=[wall / 2, half_width, half_h],
                pos=[r * np.cos(angle), r * np.sin(angle), 0.0],
                quat=yaw_quat(angle),
                **attrs,
            )
        )
    return geoms


def open_box_names(name: str) -> list[str]:
    """The geom names of an open box: its floor, then its walls at -x, +x, -y, +y."""
    return [f"{name}_floor"] + [f"{name}_wall_{side}" for side in ("nx", "px", "ny", "py")]


def open_box(
    body: mujoco.MjsBody, obj: ObjectSpec, size: tuple[float, ...], attrs: dict
) -> list[mujoco.MjsGeom]:
    """A box open at the top, centred on the body origin: a floor inside four full-height walls.
    ``attrs``: every geom's other attributes (group, contact parameters)."""
    hx, hy, hz = (v / 2 for v in size)
    wall, floor = obj.wall, obj.floor_thickness
    floor_name, *walls = open_box_names(obj.name)
    boxes = [
        (floor_name, [hx - wall, hy - wall, floor / 2], [0, 0, -hz + floor / 2]),
        (walls[0], [wall / 2, hy, hz], [-hx + wall / 2, 0, 0]),
        (walls[1], [wall / 2, hy, hz], [hx - wall / 2, 0, 0]),
        (walls[2], [hx - wall, wall / 2, hz], [0, -hy + wall / 2, 0]),
        (walls[3], [hx - wall, wall / 2, hz], [0, hy - wall / 2, 0]),
    ]
    return [
        body.add_geom(name=name, type=GEOM.mjGEOM_BOX, size=half, pos=pos, **attrs)
        for name, half, pos in boxes
    ]


__all__ = (
    "CAP_STRIPS",
    "SHELL_SHAPES",
    "WALL_SEGMENTS",
    "open_box",
    "open_box_names",
    "shell",
    "shell_names",
    "yaw_quat",
)
