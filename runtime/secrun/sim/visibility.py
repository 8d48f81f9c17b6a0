"""Visibility: whether the scene camera sees obj1 and obj2 or they are hidden (vision's **A**, DESIGN.md §5).

Rays run from the camera to nine points inside each object (its centre and eight toward its corners or
rim); an object is hidden when fewer than VISIBLE_FRACTION of them are in the camera's view and not behind
another object's geom. Absent means *covered*, not glimpsed past something in the way:

- the robot's own geoms and a held tool never block a ray: the robot knows where its arm is, and a grasp
  must not make the grasped object absent;
- an object the hand carries blocks a ray only where it covers the object looked at (that object's centre
  within its footprint, its top no higher): a cover lowered over an object hides it, a cup carried across
  the camera's line of sight to the bucket does not;
- content is seen exactly when its container is.

The hand, a held tool and the place are the robot's own or fixed, so they are never hidden.

Cost: one ``mj_multiRay`` for all rays, every ``every``-th call of :meth:`Visibility.update` (and at
once when sensing sees a vision relation change: :meth:`Visibility.recast`).
"""

from __future__ import annotations

from collections.abc import Sequence

import mujoco
import numpy as np

from secrun.sim.objects import SceneObject
from secrun.sim.scene import CONTENT_GROUP, OBJECT_GROUP

#: What rays see: objects and content (groups 0, 1); not the robot (groups 2, 3), whose own pose the
#: robot knows, so its arm passing in front of an object does not make the object absent.
RAY_GROUPS = np.array([int(g in (OBJECT_GROUP, CONTENT_GROUP)) for g in range(6)], dtype=np.uint8)
#: An object is seen when at least this fraction of its sample rays reach it. A glimpse under the rim of a
#: cover being lifted is not yet seeing the object (the uncovering is not done until the rim clears it).
VISIBLE_FRACTION = 0.5
#: Fraction of the half extents at which an object's sample points sit (inside, so rays meet its surface).
SAMPLE_SCALE = 0.7


class Visibility:
    """Which roles the scene camera cannot see, by ray casts every ``every`` calls.

    Attributes:
        every: calls of :meth:`update` between ray checks; :meth:`reset` brings the next one forward.
        hidden: per role (tool, obj1, obj2, place), True when the last ray check found it hidden.
        ray_owner, ray_blocked: per ray of the last check, the role it looks at and whether it was blocked
            (out of view, or another object's geom first).
    """

    def __init__(
        self, model: mujoco.MjModel, camera: int, objects: Sequence[SceneObject | None], every: int = 5
    ) -> None:
        """Precomputes the sample points and which role each visible geom shows.

        Args:
            model: the scene's model.
            camera: the id of the camera that decides hiddenness.
            objects: per role (tool, obj1, obj2, place) its object, None when unbound or unused.
            every: ray-cast period in calls (1: every call).
        """
        self.model = model
        self.every = max(1, every)
        self._objects = list(objects)
        self._body = np.array([o.body if o is not None else 0 for o in objects])
        # Sample points of obj1 and obj2 (the hand, a held tool and the place are the robot's own or
        # fixed, never absent), which role each ray belongs to, and which role each visible geom shows.
        # Content is seen exactly when its container is: its surface shows through the container's opening.
        seen = [
            (i, self._sample_points(o))
            for i, o in enumerate(objects)
            if i in (1, 2) and o is not None and o.kind != "content"
        ]
        containers = [j for j, c in enumerate(objects) if c is not None and c.kind == "container"]
        content = [i for i, o in enumerate(objects) if o is not None and o.kind == "content"]
        self._content_in = {i: containers[0] for i in content if containers}
        self.ray_owner = np.concatenate([np.full(len(p), i) for i, p in seen]) if seen else np.zeros(0, int)
        self._ray_samples = np.vstack([p for _, p in seen]) if seen else np.zeros((0, 3))
        self._ray_body = self._body[self.ray_owner]
        self._ray_count = np.bincount(self.ray_owner, minlength=4)
        self._ray_roles = np.flatnonzero(self._ray_count)
        self._ray_geom = np.zeros(len(self.ray_owner), dtype=np.int32)
        self._ray_dist = np.zeros(len(self.ray_owner))
        self.ray_blocked = np.zeros(len(self.ray_owner), dtype=bool)
        # A held tool is the robot's, like its arm: it never hides an object (a spoon in the soup).
        tool = objects[0]
        self._ray_exclude = int(tool.body) if tool is not None and tool.held else -1
        # One entry more than there are geoms, -1: a ray that hits nothing (geom id -1) reads it.
        self._visual_role = np.full(model.ngeom + 1, -1, dtype=np.int64)
        for i, obj in enumerate(objects):
            if obj is not None:
                # A ray meeting the content has reached the inside of its container.
                self._visual_role[list(obj.visual_geoms)] = self._content_in.get(i, i)
        self._camera = camera
        aspect = model.vis.global_.offwidth / max(1, model.vis.global_.offheight)
        half_fovy = np.radians(model.cam_fovy[camera]) / 2
        self._tan_fov = np.array([np.tan(half_fovy) * aspect, np.tan(half_fovy)])
        self._calls = 0  # update() calls so far
        self._next = 0  # the call that casts the rays next
        self.hidden = np.zeros(4, dtype=bool)
        self._flags = [False] * 4
        #: True when the last :meth:`update` cast the rays.
        self.cast = False
        #: Rays of the last check that the carried object stopped short of an object it does not cover
        #: (cast again, past it).
        self.looked_past = 0

    def reset(self) -> None:
        """Makes the next :meth:`update` cast the rays, whatever the period."""
        self._next = self._calls

    def update(self, data: mujoco.MjData, carried: int | None = None) -> list[bool]:
        """Per role, hidden or not: cast afresh when the period is due, else the last check's flags.

        Args:
            data: the simulation state.
            carried: the role (index) of the object the hand holds now, or None.
        """
        self.cast = self._calls >= self._next
        if self.cast:
            self.recast(data, carried)
        self._calls += 1
        return self._flags

    def recast(self, data: mujoco.MjData, carried: int | None = None) -> list[bool]:
        """Casts the rays now (whatever the period), and counts the period from here."""
        self.hidden = self._hidden(data, carried)
        self._flags = self.hidden.tolist()
        self._next = self._calls + self.every
        self.cast = True
        return self._flags

    @staticmethod
    def _sample_points(obj: SceneObject) -> np.ndarray:
        """Points inside the object, body frame: its centre and 8 points toward its corners / rim."""
        h = obj.half_size * SAMPLE_SCALE
        signs = np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)], dtype=float)
        if obj.shape != "box":
            signs[:, :2] /= np.sqrt(2.0)  # on a circle of the radius, not the bounding box's corners
        return np.vstack([np.zeros(3), signs * h])

    def _hidden(self, data: mujoco.MjData, carried: int | None = None) -> np.ndarray:
        """Per role: fewer than VISIBLE_FRACTION of its sample points are in view and not behind another
        object's geom (one multi-ray for all; a second, past the carried object, for the rays it stopped
        short of an object it does not cover)."""
        hidden = np.zeros(4, dtype=bool)
        if not len(self.ray_owner):
            return hidden
        # Few numpy calls on arrays this small (each costs about a microsecond, whatever it computes).
        cam_pos = data.cam_xpos[self._camera]
        cam_rot = data.cam_xmat[self._camera].reshape(3, 3)
        bodies = self._ray_body
        points = (
            data.xpos[bodies] + (data.xmat[bodies].reshape(-1, 3, 3) @ self._ray_samples[:, :, None])[:, :, 0]
        )
        rays = points - cam_pos
        length = np.sqrt((rays * rays).sum(1))
        local = rays @ cam_rot
        depth = -local[:, 2]
        in_view = (depth > 0) & (
            np.abs(local[:, :2]) <= self._tan_fov * np.maximum(depth, 1e-9)[:, None]
        ).all(1)
        n = len(points)
        mujoco.mj_multiRay(
            self.model,
            data,
            cam_pos,
            (rays / length[:, None]).ravel(),
            RAY_GROUPS,
            1,
            self._ray_exclude,
            self._ray_geom,
            self._ray_dist,
            None,
            n,
            float(length.max() + 1.0),
        )
        hit = self._ray_geom
        owner = self._visual_role[hit]  # -1 where no geom was hit (hit = -1 reads the guard at the end)
        self.looked_past = 0
        if carried is not None and self._ray_exclude < 0:
            past = (owner == carried) & (self.ray_owner != carried) & ~self._covers(data, carried)
            self.looked_past = int(past.sum())
            if past.any():
                self._cast_past(data, cam_pos, rays, length, past, int(self._body[carried]))
                hit = self._ray_geom
                owner = self._visual_role[hit]
        blocked = (hit >= 0) & (owner != self.ray_owner) & (self._ray_dist < length - 1e-6)
        self.ray_blocked = ~in_view | blocked
        # Per role, the fraction of its rays that reach it (obj1 and obj2 are the only owners).
        seen = np.bincount(self.ray_owner, weights=~self.ray_blocked, minlength=4)
        hidden[self._ray_roles] = seen[self._ray_roles] < VISIBLE_FRACTION * self._ray_count[self._ray_roles]
        for content, container in self._content_in.items():
            hidden[content] = hidden[container]
        return hidden

    def _covers(self, data: mujoco.MjData, carried: int) -> np.ndarray:
        """Per ray: the carried object covers the object the ray looks at (its centre inside the carried
        object's footprint, its top no higher)."""
        obj = self._objects[carried]
        assert obj is not None
        lo, hi = obj.box(self.model, data)
        covered = np.zeros(5, dtype=bool)
        for role in (1, 2):
            other = self._objects[role]
            if other is None or role == carried:
                continue
            centre = data.xpos[other.body]
            inside = bool((lo[:2] <= centre[:2]).all() and (centre[:2] <= hi[:2]).all())
            covered[role] = inside and other.top_z(data) <= float(hi[2])
        return covered[self.ray_owner]

    def _cast_past(
        self,
        data: mujoco.MjData,
        cam_pos: np.ndarray,
        rays: np.ndarray,
        length: np.ndarray,
        which: np.ndarray,
        body: int,
    ) -> None:
        """Casts the rays ``which`` again, through ``body`` (the carried object), and keeps what they hit."""
        idx = np.flatnonzero(which)
        geom = np.zeros(len(idx), dtype=np.int32)
        dist = np.zeros(len(idx))
        mujoco.mj_multiRay(
            self.model,
            data,
            cam_pos,
            (rays[idx] / length[idx, None]).ravel(),
            RAY_GROUPS,
            1,
            body,
            geom,
            dist,
            None,
            len(idx),
            float(length.max() + 1.0),
        )
        self._ray_geom[idx], self._ray_dist[idx] = geom, dist


__all__ = ("RAY_GROUPS", "SAMPLE_SCALE", "VISIBLE_FRACTION", "Visibility")
