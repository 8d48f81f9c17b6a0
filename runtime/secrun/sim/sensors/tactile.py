"""``tactile``: the finger pads' touch sensors, or a held tool's own contact.

T when a pad's touch sensor reads more than ``touch_force`` *and* that pad is in contact with the role's
object (one pad is enough). A held tool has no touch sensor of its own (the pads always touch it), so for
a held tool tactile means its own geoms are in contact. Never A: touch cannot fail to see. Touch is on the
robot: a pair without the tool is decided as by vision (lint reports it, ``sensor-mismatch``).
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import mujoco

from secrun.sim.sensors._kind import Decide, in_contact, never, register
from secrun.sim.sensors.vision import vision
from secrun.spec import Sensor

if TYPE_CHECKING:
    from secrun.sim.sensing import Sensing


@register(Sensor.TACTILE)
def tactile(sensing: Sensing, row: int, a: int, b: int) -> Decide:
    """The pads (the hand), or the held tool's contact; vision for a pair without the tool."""
    if a != 0:
        return vision(sensing, row, a, b)
    if not sensing.hand:
        return in_contact(sensing, row)
    force = sensing.thresholds.touch_force
    # Per pad: where this tick's read holds its touch sensor, and its contact sensor with role b.
    pads = [(at, pad[b]) for at, pad in zip(sensing.touch_at, sensing.pad_sensor, strict=True)]
    pads = [(at, k) for at, k in pads if k is not None]
    if len(pads) == 2:
        (left_at, left), (right_at, right) = pads

        def both(data: mujoco.MjData, read: list[float]) -> bool:
            return (read[left_at] > force and read[left] > 0) or (read[right_at] > force and read[right] > 0)

        return both
    if len(pads) == 1:
        ((at, k),) = pads

        def one(data: mujoco.MjData, read: list[float]) -> bool:
            return read[at] > force and read[k] > 0

        return one
    return never


__all__ = ("tactile",)
