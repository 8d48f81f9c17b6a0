"""``vision``: the scene camera's view of two objects, touching or apart, and absent when covered.

T when the two objects are in contact, not through a third object, or closer than ``contact_margin`` with
nothing between them (:mod:`secrun.sim.nearness`: a cube on a container's floor is not touching the table
under it, however thin the floor, nor what stands outside a wall it leans on); with ``inside``
(``[variable, vision, inside]``) only when the first is inside the second (within its opening and down in
it, not on its rim or against its outer wall). **A** when either is covered (:mod:`secrun.sim.visibility`;
only vision reads A, touch, force and proprioception do not): rays from the scene camera to nine points
inside the object find fewer than half of them in its view (it looks elsewhere), or find them behind other
objects and so do the views from around it (something stands over it). The arm, the hand, a held tool and
what the hand carries hide nothing, but for a carried cover lowered over the object. Content is seen
exactly when its container is. The A is applied by :class:`secrun.sim.sensing.Sensing` to every row whose
kind ``sees``; this file decides touching.

Every other kind decides a pair without the tool as vision does (:func:`vision`), and force gates its push
by vision's touching (:func:`touching`).
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import mujoco

from secrun.sim.sensors._kind import Decide, in_contact, register
from secrun.spec import Sensor

if TYPE_CHECKING:
    from secrun.sim.sensing import Sensing


@register(Sensor.VISION, sees=True)
def vision(sensing: Sensing, row: int, a: int, b: int) -> Decide:
    """Touching as the camera sees it (:func:`touching`), and with ``inside`` only the first in the second."""
    decide = touching(sensing, row, a, b)
    return inside(sensing, row, a, b, decide) if sensing.inside[row] else decide


def touching(sensing: Sensing, row: int, a: int, b: int) -> Decide:
    """In contact and not through a third object, or (both roles with geoms) nearer than the margin with
    nothing between; the far test of the pair bounds runs once a tick, for the first row that needs it."""
    if not (a in sensing.members and b in sensing.members):
        return in_contact(sensing, row)
    k = sensing.row_sensor[row]
    between, bounds = sensing.between, sensing.bounds

    def decide(data: mujoco.MjData, read: list[float]) -> bool:
        if k is not None and read[k] > 0:  # not through a third object (a floor it passed into for a moment)
            return not between.through(data, a, b, sensing.ticks)
        far = sensing.far
        if far is None:
            far = sensing.far = bounds.far_rows(data)
        return not far[row] and between.near(data, a, b, sensing.ticks)

    return decide


def inside(sensing: Sensing, row: int, a: int, b: int, decide: Decide) -> Decide:
    """``decide``, and then the first role (``a``) inside the second (``b``): ``[…, inside]``."""
    holder, held = sensing.objects[b], sensing.objects[a]

    def decide_inside(data: mujoco.MjData, read: list[float]) -> bool:
        return decide(data, read) and holder is not None and held is not None and holder.holds(data, held)

    return decide_inside


__all__ = ("inside", "touching", "vision")
