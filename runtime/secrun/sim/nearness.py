"""Vision's nearness of two objects that are not in contact: closer than the contact margin, with nothing in
the gap (DESIGN.md §5). Shared by the six relations of a run (:mod:`secrun.sim.sensing`) and the every-pair
relations of a task's trace (:mod:`secrun.sim.task_state`), so that both judge a pair alike.

A gap filled by a third object is not touching, however thin: a cube on a container's floor is near the
table only through the floor. Cost: the geoms' world boxes rule out most geom pairs; ``mj_geomDistance``
runs only for those whose boxes come within the margin.
"""

from __future__ import annotations

import mujoco
import numpy as np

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


__all__ = ("GAP_INSIDE", "near_with_nothing_between")
