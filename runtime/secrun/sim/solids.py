"""Solid matter, as vision's "nothing between" (:mod:`secrun.sim.nearness`) looks for it: whether points lie
inside geoms (exactly for boxes, cylinders and spheres; by the geom's own box for other shapes), and
whether a segment is blocked by solid on its way.
"""

from __future__ import annotations

import math

import mujoco
import numpy as np

#: How deep inside the other objects' solid a point of a gap must lie for them to lie across it, and the step
#: at which a gap is checked [m]: a quarter of the thinnest wall or floor a scene may have (1 mm), many times
#: what a resting contact sinks (about 0.01 mm).
GAP_INSIDE = 0.00025

Boxes = tuple[np.ndarray, np.ndarray]  # low and high corners, one row per geom [m]
#: What may lie between: geom ids, and their world boxes (low, high corners) this tick.
Fillers = tuple[np.ndarray, np.ndarray, np.ndarray]

_BOX, _CYLINDER, _SPHERE = (
    int(t) for t in (mujoco.mjtGeom.mjGEOM_BOX, mujoco.mjtGeom.mjGEOM_CYLINDER, mujoco.mjtGeom.mjGEOM_SPHERE)
)


def into(
    data: mujoco.MjData, geom: int, surface: np.ndarray, direction: np.ndarray, length: float
) -> tuple[np.ndarray, np.ndarray, int]:
    """The segment from the other geom's ``surface`` point into ``geom``, along ``direction``, ``length``
    long, moved twice :data:`GAP_INSIDE` across toward the geom's centre (a box's contacts lie on its
    corners, whence the points around would stick out); and the geom, that the segment counts only where it
    lies :data:`GAP_INSIDE` deep in it."""
    across = data.geom_xpos[geom] - surface
    across -= (across @ direction) * direction
    size = float(np.linalg.norm(across))
    shift = min(2 * GAP_INSIDE, size)
    start = surface + (shift / size) * across if size > 0.0 else surface
    return start, start + length * direction, geom


def blocked(
    model: mujoco.MjModel,
    data: mujoco.MjData,
    fillers: Fillers,
    pair: Fillers,
    start: np.ndarray,
    end: np.ndarray,
    within: int | None = None,
) -> bool:
    """The segment ``start`` → ``end`` (world [m]) is blocked: at some point of it (checked every
    :data:`GAP_INSIDE`) the ``fillers`` hold that point and the four points :data:`GAP_INSIDE` from it across
    the segment, and the two that far along it lie in them or the ``pair`` (the two objects themselves);
    with ``within`` (a geom), only points with all six inside that geom count (a filler that deep in it)."""
    along = end - start
    length = float(np.linalg.norm(along))
    steps = np.linspace(0.0, 1.0, max(2, math.ceil(length / GAP_INSIDE) + 1))
    # One pass over all the points: per sample its centre, four across the segment, then two along it.
    points = (start + steps[:, None] * along)[:, None] + GAP_INSIDE * _probes(along, length)[None]
    flat = points.reshape(-1, 3)
    geoms, lo, hi = (np.concatenate((f, p)) for f, p in zip(fillers, pair, strict=True))
    boxed = ((lo[:, None] <= flat[None]) & (flat[None] <= hi[:, None])).all(2)
    candidates = np.flatnonzero(boxed.any(1))
    filler = candidates < len(fillers[0])
    if not filler.any():
        return False
    held = (inside(model, data, geoms[candidates], flat) & boxed[candidates]).reshape(
        len(candidates), *points.shape[:2]
    )
    shut = held[filler, :, :5].any(0).all(1) & held[:, :, 5:].any(0).all(1)
    if within is not None and shut.any():
        shut &= inside(model, data, np.array([within]), flat)[0].reshape(points.shape[:2]).all(1)
    return bool(shut.any())


def _probes(along: np.ndarray, length: float) -> np.ndarray:
    """Unit offsets of the points looked at around a point of a segment: none (the point itself), two
    perpendicular axes both ways, then the segment's own direction both ways (with no direction: the
    vertical and the world's x and y)."""
    axis = np.array([0.0, 0.0, 1.0]) if length < 1e-9 else along / length
    u = np.cross(axis, np.eye(3)[int(np.argmin(np.abs(axis)))])
    u /= np.linalg.norm(u)
    w = np.cross(axis, u)
    return np.array([np.zeros(3), u, -u, w, -w, axis, -axis])


def inside(model: mujoco.MjModel, data: mujoco.MjData, geoms: np.ndarray, points: np.ndarray) -> np.ndarray:
    """Per geom and point (world [m]): the point lies inside the geom (exact for boxes, cylinders and
    spheres; other shapes by the geom's own box)."""
    rot = data.geom_xmat[geoms].reshape(-1, 3, 3)
    local = (points[None] - data.geom_xpos[geoms][:, None]) @ rot  # each geom's frame: R^T (p - centre)
    size, kind = model.geom_size[geoms][:, None], model.geom_type[geoms]
    inside = (np.abs(local) <= size).all(2)  # boxes, the most of the walls and floors
    for shape in np.unique(kind[kind != _BOX]):
        rows = kind == shape
        near, half = local[rows], size[rows]
        if shape == _CYLINDER:
            radial = np.hypot(near[..., 0], near[..., 1])
            inside[rows] = (radial <= half[..., 0]) & (np.abs(near[..., 2]) <= half[..., 1])
        elif shape == _SPHERE:
            inside[rows] = np.linalg.norm(near, axis=2) <= half[..., 0]
        else:
            aabb = model.geom_aabb[geoms[rows]][:, None]
            inside[rows] = (np.abs(near - aabb[..., :3]) <= aabb[..., 3:]).all(2)
    return inside


__all__ = ("GAP_INSIDE", "Boxes", "Fillers", "blocked", "inside", "into")
