"""The objects a scene binds to the roles, as the sim layer sees them (geometry + MuJoCo ids).

The scene builder (sim/scene.py) creates one SceneObject per bound role; primitives resolve abstract
positions from them, sensing maps contacts to roles through their geom ids.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import mujoco
import numpy as np

from secrun.spec import Capability, Role


def geom_boxes(
    model: mujoco.MjModel, data: mujoco.MjData, geoms: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """World axis-aligned boxes of some geoms: low and high corners, one row per geom [m]."""
    rot = data.geom_xmat[geoms].reshape(-1, 3, 3)
    aabb = model.geom_aabb[geoms]
    centre = data.geom_xpos[geoms] + (rot @ aabb[:, :3, None])[:, :, 0]
    half = (np.abs(rot) @ aabb[:, 3:, None])[:, :, 0]
    return centre - half, centre + half


@dataclass
class SceneObject:
    """A real object bound to a role.

    Attributes:
        role: the role it plays.
        name: its name in the scene file and the MuJoCo body name.
        body: MuJoCo body id (the place is a static body).
        geoms: ids of its colliding geoms.
        shape: "box" | "cylinder" | "sphere" (a container or cover is built from several geoms).
        half_size: half extents of its bounding box in its body frame, x, y, z [m].
        capabilities: what it offers (graspable, support, container, ...).
        inner_radius: a container's inner radius [m] (stirring), else None.
        opening: half extents (x, y) of a container's or open box's inside, body frame [m], else None.
        floor: a container's or open box's floor thickness [m] (0 for other objects).
        held: True for a tool that starts in the hand.
        visual_geoms: geoms the camera's ray casts count as seeing this object.
        kind: what the scene file calls it: box | cylinder | sphere | cover | container | open_box |
            content | hand | table (``shape`` is its outer form: a cover or container is a "cylinder",
            content too; an open box a "box").
    """

    role: Role
    name: str
    body: int
    geoms: tuple[int, ...]
    shape: str
    half_size: np.ndarray
    capabilities: tuple[Capability, ...] = ()
    inner_radius: float | None = None
    opening: np.ndarray | None = None
    floor: float = 0.0
    held: bool = False
    visual_geoms: tuple[int, ...] = field(default=())
    kind: str = ""

    def position(self, data: mujoco.MjData) -> np.ndarray:
        """Centre of its body in world coordinates [m]."""
        return data.xpos[self.body].copy()

    def rotation(self, data: mujoco.MjData) -> np.ndarray:
        """Orientation of its body, a 3x3 rotation matrix (body -> world)."""
        return data.xmat[self.body].reshape(3, 3).copy()

    def top_z(self, data: mujoco.MjData) -> float:
        """World height of its top [m] (upright objects: centre + half height)."""
        return float(data.xpos[self.body][2] + self.half_size[2])

    def bottom_z(self, data: mujoco.MjData) -> float:
        """World height of its bottom [m]."""
        return float(data.xpos[self.body][2] - self.half_size[2])

    def tip(self, data: mujoco.MjData) -> np.ndarray:
        """The bottom centre in its own frame, in world coordinates [m]: a held tool's tip (it hangs
        upright from the pads)."""
        down = np.array([0.0, 0.0, -self.half_size[2]])
        return data.xpos[self.body] + data.xmat[self.body].reshape(3, 3) @ down

    def box(self, model: mujoco.MjModel, data: mujoco.MjData) -> tuple[np.ndarray, np.ndarray]:
        """The world axis-aligned box around its colliding geoms now: low and high corners [m]."""
        lo, hi = geom_boxes(model, data, np.array(self.geoms, dtype=int))
        return lo.min(0), hi.max(0)

    def floor_z(self, data: mujoco.MjData) -> float:
        """World height of the top of its floor [m]: where something inside it stands."""
        return self.bottom_z(data) + self.floor

    def holds(self, data: mujoco.MjData, other: SceneObject) -> bool:
        """``other`` is inside this container or open box: its centre within the opening, and it is down in
        it (its bottom lower than the rim by at least half its own height, or half the inside's depth)."""
        if self.opening is None:
            return False
        local = self.rotation(data).T @ (other.position(data) - self.position(data))
        if self.shape == "box":
            within = bool((np.abs(local[:2]) <= self.opening).all())
        else:
            within = float(np.hypot(local[0], local[1])) <= float(self.opening[0])
        depth = self.top_z(data) - self.floor_z(data)
        down = self.top_z(data) - other.bottom_z(data) >= min(other.half_size[2], depth / 2)
        return within and down

    def contains(self, data: mujoco.MjData, point: np.ndarray, grow: float = 0.0) -> bool:
        """``point`` (world) lies inside its box, or its upright cylinder for any other shape, grown by
        ``grow`` [m] on every side."""
        local = data.xmat[self.body].reshape(3, 3).T @ (point - data.xpos[self.body])
        if self.shape == "box":
            return bool((np.abs(local) <= self.half_size + grow).all())
        radial = np.hypot(local[0], local[1])
        return bool(radial <= self.half_size[0] + grow and abs(local[2]) <= self.half_size[2] + grow)
