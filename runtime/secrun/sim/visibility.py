"""Visibility: whether obj1 and obj2 are *covered* (vision's **A**), judged by ray casts from the camera.

A means covered, as the SEC's A does: an object under a cover, not one glimpsed past something in the way
from one viewpoint. Rays run from the camera to nine points inside each object (its centre and eight toward
its corners or rim); a point is seen when it is in the camera's field of view and no other object's geom
comes first. An object is then

- **seen** when at least VISIBLE_FRACTION of its points are;
- **absent** when fewer than that fraction lie in the camera's field of view at all: the camera does not
  look there (an object knocked or taken out of view);
- otherwise (in view, but something stands in front of it) looked at again from AROUND, seventeen
  directions of the upper hemisphere (the zenith, eight azimuths at 45° and eight at 15° elevation), rays
  from AROUND_DISTANCE away to the same nine points: **absent** only when no one of those views sees the
  fraction either. An object behind another, under a same-size box stacked on it, or inside a bin whose
  wall faces the camera, is seen from above or the side; one under a cover put down over it is seen from
  nowhere.

What blocks a ray:

- the robot's own geoms and a held tool never do: the robot knows where its arm is, and a grasp must not
  make the grasped object absent;
- an object the hand carries does only where it *encloses* the object looked at (that object's footprint
  within the carried object's, the carried object's top above it and its rim more than ENCLOSE_DEPTH below
  that object's top: a cover lowered over it), never where it merely passes above or in front of it;
- every other object does, as it stands.

Content is seen exactly when its container is. The hand, a held tool and the place are the robot's own or
fixed, so they are never hidden.

Cost: one ``mj_multiRay`` for all rays, every ``every``-th call of :meth:`Visibility.update` (and at once
when sensing sees a vision relation change: :meth:`Visibility.recast`); a second, past the carried object,
only for the rays it stopped short of an object it does not enclose; the views from AROUND (one
``mj_multiRay`` of nine rays each, until one sees the object) only for an object the camera finds hidden.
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
#: Elevations [deg] and azimuths per elevation of the views an object hidden from the camera is looked at
#: from: enough low views to see past the side of whatever stands in front, and the zenith, which sees
#: past what stands beside it.
AROUND_ELEVATIONS = ((90.0, 1), (45.0, 8), (15.0, 8))
#: How far from an object's centre the views from AROUND stand [m]: outside whatever stands on the table
#: around it, and far enough that their rays to the nine points run nearly parallel, as a camera's do.
AROUND_DISTANCE = 1.0
#: How far below the top of an object a carried object's rim must reach to enclose it [m] (at most half
#: the object's height): a cup set down on a bucket of its own width presses a fraction of a millimetre
#: into it, which does not put the bucket under it.
ENCLOSE_DEPTH = 0.005
#: How far [m] (or in quaternion units) bodies may have moved since the last views from AROUND for these
#: to be kept: resting objects settle by far less.
STILL = 1e-5


def _around() -> np.ndarray:
    """Unit vectors from an object toward the views from AROUND, world frame, one row per view."""
    views = []
    for elevation, count in AROUND_ELEVATIONS:
        e = np.radians(elevation)
        for k in range(count):
            a = 2 * np.pi * k / count
            views.append((np.cos(e) * np.cos(a), np.cos(e) * np.sin(a), np.sin(e)))
    return np.array(views)


#: The views an object the camera finds hidden is looked at from: unit vectors, object to view, world.
AROUND = _around()


class Visibility:
    """Which roles are covered, by ray casts from the scene camera every ``every`` calls.

    Attributes:
        every: calls of :meth:`update` between ray checks; :meth:`reset` brings the next one forward.
        hidden: per role (tool, obj1, obj2, place), True when the last ray check found it absent.
        ray_owner, ray_blocked: per ray of the last check from the scene camera, the role it looks at and
            whether it was blocked (out of view, or another object's geom first).
        looked_past: rays of the last check that the carried object stopped short of an object it does not
            enclose (cast again, past it).
        looked_around: roles of the last check the camera found hidden, looked at from AROUND.
        cast: True when the last :meth:`update` cast the rays.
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
        self.cast = False
        self.looked_past = 0
        self.looked_around = 0
        # The views from AROUND: their hits, one row per view; the last answer per role, and the bodies
        # whose moving may change it (every body with a geom the rays see).
        self._view_geom = np.zeros((len(AROUND), int(self._ray_count.max(initial=0))), dtype=np.int32)
        self._view_dist = np.zeros(self._view_geom.shape)
        self._around: dict[int, tuple[np.ndarray, int, bool]] = {}
        groups = model.geom_group
        self._ray_bodies = np.unique(model.geom_bodyid[(groups == OBJECT_GROUP) | (groups == CONTENT_GROUP)])

    def reset(self) -> None:
        """Makes the next :meth:`update` cast the rays, whatever the period."""
        self._next = self._calls

    def update(self, data: mujoco.MjData, carried: int | None = None) -> list[bool]:
        """Per role, absent or not: cast afresh when the period is due, else the last check's flags.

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
        """Per role: absent as the module docstring says (one multi-ray from the camera for all rays; a
        second, past the carried object, for the rays it stopped short of an object it does not enclose;
        the views from AROUND for a role the camera finds hidden while in its view)."""
        hidden = np.zeros(4, dtype=bool)
        self.looked_past = self.looked_around = 0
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
        # What the carried object encloses, worked out only when a ray or a view needs it.
        # (A held tool takes the hand: nothing else is carried, and the tool is cast past anyway.)
        carrier = carried if self._ray_exclude < 0 else None
        encloses: np.ndarray | None = None
        if carrier is not None:
            stopped = (owner == carrier) & (self.ray_owner != carrier)
            if stopped.any():
                encloses = self._encloses(data, carrier)
                past = stopped & ~encloses[self.ray_owner]
                self.looked_past = int(past.sum())
                if past.any():
                    self._cast_past(data, cam_pos, rays, length, past, int(self._body[carrier]))
                    hit = self._ray_geom
                    owner = self._visual_role[hit]
        blocked = (hit >= 0) & (owner != self.ray_owner) & (self._ray_dist < length - 1e-6)
        self.ray_blocked = ~in_view | blocked
        # Per role, how many of its rays reach it, and how many lie in the camera's view at all.
        seen = np.bincount(self.ray_owner, weights=~self.ray_blocked, minlength=4)
        viewed = np.bincount(self.ray_owner, weights=in_view, minlength=4)
        enough = VISIBLE_FRACTION * self._ray_count
        for role in self._ray_roles:
            if seen[role] >= enough[role]:
                continue
            if viewed[role] < enough[role]:
                hidden[role] = True  # out of the camera's view: nothing says it is still there
                continue
            self.looked_around += 1
            exclude = self._ray_exclude
            if carrier is not None and carrier != role:
                if encloses is None:
                    encloses = self._encloses(data, carrier)
                if not encloses[role]:
                    exclude = int(self._body[carrier])
            hidden[role] = not self._seen_around(data, role, points[self.ray_owner == role], exclude)
        for content, container in self._content_in.items():
            hidden[content] = hidden[container]
        return hidden

    def _encloses(self, data: mujoco.MjData, carried: int) -> np.ndarray:
        """Per role: the carried object encloses that role's object (its footprint within the carried
        object's, the carried object's top above its top, and the carried object's rim more than
        ENCLOSE_DEPTH, or half its height, below its top): a cover lowered over it."""
        obj = self._objects[carried]
        assert obj is not None
        lo, hi = obj.box(self.model, data)
        encloses = np.zeros(4, dtype=bool)
        for role in (1, 2):
            other = self._objects[role]
            if other is None or role == carried or not other.geoms:
                continue
            olo, ohi = other.box(self.model, data)
            within = bool((lo[:2] <= olo[:2]).all() and (ohi[:2] <= hi[:2]).all())
            depth = min(ENCLOSE_DEPTH, float(ohi[2] - olo[2]) / 2)
            encloses[role] = within and hi[2] > ohi[2] and lo[2] < ohi[2] - depth
        return encloses

    def _seen_around(self, data: mujoco.MjData, role: int, points: np.ndarray, exclude: int) -> bool:
        """Whether one of the views from AROUND sees the fraction of the role's sample points (world,
        ``points``), rays cast past the body ``exclude`` (-1: none). The answer of the last check is kept
        while nothing the rays can meet has moved (a covered object at rest costs no rays)."""
        key = np.concatenate((data.xpos[self._ray_bodies].ravel(), data.xquat[self._ray_bodies].ravel()))
        last = self._around.get(role)
        if last is not None and last[1] == exclude and np.abs(last[0] - key).max() < STILL:
            return last[2]
        views = data.xpos[self._body[role]] + AROUND_DISTANCE * AROUND
        rays = points[None, :, :] - views[:, None, :]
        length = np.sqrt((rays * rays).sum(2))
        unit = rays / length[:, :, None]
        geom, dist, n = self._view_geom, self._view_dist, len(points)
        cutoff = float(length.max() + 1.0)
        seen = False
        # The zenith first, alone: it sees past whatever merely stands beside the object, the usual case.
        for first, last_view in ((0, 1), (1, len(views))):
            for v in range(first, last_view):
                mujoco.mj_multiRay(
                    self.model, data, views[v], unit[v].ravel(), RAY_GROUPS, 1, exclude, geom[v], dist[v],
                    None, n, cutoff,
                )  # fmt: skip
            g, d = geom[first:last_view, :n], dist[first:last_view, :n]
            blocked = (g >= 0) & (self._visual_role[g] != role) & (d < length[first:last_view] - 1e-6)
            if (n - blocked.sum(1) >= VISIBLE_FRACTION * n).any():
                seen = True
                break
        self._around[role] = (key, exclude, seen)
        return seen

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


__all__ = (
    "AROUND",
    "AROUND_DISTANCE",
    "AROUND_ELEVATIONS",
    "ENCLOSE_DEPTH",
    "RAY_GROUPS",
    "SAMPLE_SCALE",
    "STILL",
    "VISIBLE_FRACTION",
    "Visibility",
)
