"""``position``: proprioception, the tool's working point against the object's bounds.

T when the tool's working point (the TCP, or a held tool's tip: :meth:`secrun.sim.sensing.Sensing.
working_point`) lies inside the object's bounding box (an upright cylinder for round shapes) grown by
``contact_margin``, whatever the physics does. Never A. A pair without the tool is decided as by vision.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import mujoco

from secrun.sim.sensors._kind import Decide, never, register
from secrun.sim.sensors.vision import vision
from secrun.spec import Sensor

if TYPE_CHECKING:
    from secrun.sim.sensing import Sensing


@register(Sensor.POSITION)
def position(sensing: Sensing, row: int, a: int, b: int) -> Decide:
    """The working point inside role ``b``'s box grown by the margin; vision for a pair without the tool."""
    if a != 0:
        return vision(sensing, row, a, b)
    obj, margin = sensing.objects[b], sensing.thresholds.contact_margin
    if obj is None:
        return never
    working_point = sensing.working_point

    def decide(data: mujoco.MjData, read: list[float]) -> bool:
        return obj.contains(data, working_point(data), margin)

    return decide


__all__ = ("position",)
