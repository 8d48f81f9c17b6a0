"""Vision's nearness of two objects that are not in contact: closer than the contact margin, with nothing in
the gap (DESIGN.md §5); and the cheap test before it that rules out the pairs surely farther apart.
Shared by the six relations of a run (:mod:`secrun.sim.sensing`) and the every-pair
relations of a task's trace (:mod:`secrun.sim.task_state`), so that both judge a pair alike.

A gap filled by a third object is not touching, however thin: a cube on a container's floor is near the
table only through the floor. Cost: the geoms' world boxes rule out most geom pairs; ``mj_geomDistance``
runs only for those whose boxes come within the margin.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import mujoco
import numpy as np

from secrun.sim.objects import SceneObject, geom_boxes
from secrun.spec import PAIRS, Role

_INDEX = {role: i for i, role in enumerate((Role.TOOL, Role.OBJ1, Role.OBJ2, Role.PLACE))}
#: Role indices (tool, obj1, obj2, place) of the six pairs, row order R1..R6.
_PAIRS = np.array([(_INDEX[a], _INDEX[b]) for a, b in PAIRS])

#: How far inside a third object's box the middle of a gap must lie for that object to fill the gap [m].
GAP_INSIDE = 0.0005

Boxes = tuple[np.ndarray, np.ndarray]  # low and high corners, one row per geom [m]


def near_with_nothing_between(
    model: mujoco.MjModel,
    data: mujoco.MjData,
    geoms: tuple[np.ndarray, np.ndarray],
    boxes: tuple[Boxes, Boxes],
    fillers: Boxes,
    margin: float,
    fromto: np.ndarray,
) -> bool:
    """Some geom of the first object comes closer than ``margin`` to one of the second, and the middle of
    that gap lies in none of the ``fillers`` (the boxes of the objects in contact with both).

    Args:
        model, data: the simulation.
        geoms: the two objects' colliding geom ids.
        boxes: the world boxes of those geoms, this tick (:func:`secrun.sim.objects.geom_boxes`).
        fillers: the world boxes of the geoms that could fill the gap.
        margin: the contact margin [m].
        fromto: six floats ``mj_geomDistance`` writes the closest points into (kept to spare allocations).
    """
    (ga, gb), ((lo_a, hi_a), (lo_b, hi_b)), (lo_c, hi_c) = geoms, boxes, fillers
    gap = np.maximum(lo_b[None] - hi_a[:, None], lo_a[:, None] - hi_b[None]).max(2)
    for i, j in zip(*np.nonzero(gap < margin), strict=True):
        if mujoco.mj_geomDistance(model, data, int(ga[i]), int(gb[j]), margin, fromto) >= margin:
            continue
        # The gap's middle well inside a third object's box: that object fills the gap. (Two boxes side by
        # side on the table may find their closest points at their bottom edges, on the table's top face: a
        # hair's penetration is not filling the gap.)
        middle = (fromto[:3] + fromto[3:]) / 2
        if not ((lo_c + GAP_INSIDE <= middle) & (middle <= hi_c - GAP_INSIDE)).all(axis=1).any():
            return True
    return False


class PairBounds:
    """Per role pair R1..R6, whether the two are surely farther apart than the margin: one vectorised test
    for all six pairs, so that only the pairs it cannot rule out go to :func:`near_with_nothing_between`.

    Each role's bound is a sphere fixed in its body frame that holds all its colliding geoms (the hand's
    centred among its geoms, not at the flange, and grown by ``opening``); a static box place (the table) is
    far better bounded by its own world box than by a sphere.

    Attributes:
        margin: the contact margin [m] the test is for.
    """

    def __init__(
        self,
        model: mujoco.MjModel,
        data: mujoco.MjData,
        objects: Sequence[SceneObject | None],
        members: Mapping[int, np.ndarray],
        opening: float = 0.0,
        margin: float = 0.0,
    ) -> None:
        """Measures the bounds at the current state.

        Args:
            model, data: the simulation. objects: per role, its object or None. members: per role with
                geoms, its colliding geom ids. opening: what the hand's bound (role 0) grows by [m].
            margin: the contact margin [m].
        """
        self.margin = margin
        self._body = np.array([o.body if o is not None else 0 for o in objects])
        self._radius = np.zeros(4)
        self._centre_local = np.zeros((4, 3))
        for i, geoms in members.items():
            body_pos, body_rot = data.xpos[self._body[i]], data.xmat[self._body[i]].reshape(3, 3)
            local = (data.geom_xpos[geoms] - body_pos) @ body_rot
            rbound = model.geom_rbound[geoms]
            centre = ((local - rbound[:, None]).min(0) + (local + rbound[:, None]).max(0)) / 2
            self._centre_local[i] = centre
            grown = opening if i == 0 else 0.0
            self._radius[i] = float((np.linalg.norm(local - centre, axis=1) + rbound).max()) + grown
        self._pair_a, self._pair_b = _PAIRS[:, 0].copy(), _PAIRS[:, 1].copy()
        place = objects[3]
        self._place_box = None
        if place is not None and place.geoms and model.body_dofnum[place.body] == 0 and place.shape == "box":
            lo, hi = geom_boxes(model, data, members[3])
            self._place_box = (lo.min(0), hi.max(0))
        self._place_rows = np.flatnonzero(self._pair_b == 3)
        self._place_other = self._pair_a[self._place_rows]
        # Reach without the margin: the radii of the pair (the place's box: only the other's radius).
        self._reach = self._radius[self._pair_a] + self._radius[self._pair_b]
        if self._place_box is not None:
            self._reach[self._place_rows] = self._radius[self._place_other]

    def far(self, data: mujoco.MjData) -> np.ndarray:
        """Per pair row: surely farther apart than the margin."""
        # Squared distances against squared reach (radii + margin): no square roots, few numpy calls (each
        # costs about a microsecond on arrays this small, whatever it computes).
        body = self._body
        turned = data.xmat[body].reshape(-1, 3, 3) @ self._centre_local[:, :, None]
        centre = data.xpos[body] + turned[:, :, 0]
        apart = centre[self._pair_a] - centre[self._pair_b]
        distance2 = (apart * apart).sum(1)
        if self._place_box is not None:
            lo, hi = self._place_box
            outside = np.maximum(np.maximum(lo - centre, centre - hi), 0.0)
            distance2[self._place_rows] = (outside * outside).sum(1)[self._place_other]
        return distance2 >= (self._reach + self.margin) ** 2


__all__ = ("GAP_INSIDE", "PairBounds", "near_with_nothing_between")
