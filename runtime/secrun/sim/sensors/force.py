"""``force``: the wrist's force sensor, a push against the tool while it touches the object.

T when the wrist force, with the gripper's own weight removed, pushes back along the pair's axis (up for
the place, from the object toward the tool otherwise) by more than ``force``, while the tool touches that
object (as vision decides it: :func:`secrun.sim.sensors.vision.touching`). The gate is needed because the
wrist cannot tell *which* object pushes. The push is low-pass filtered (20 ms) and released only below
half the threshold, so an impact's bounce is one touch (:mod:`secrun.sim.push_latch`); it is read only
while the gate holds. Never A. A pair without the tool is decided as by vision (lint: ``sensor-mismatch``).
"""

from __future__ import annotations

from collections.abc import Callable
from typing import TYPE_CHECKING

import mujoco
import numpy as np

from secrun.sim.push_latch import PushLatch
from secrun.sim.sensors._kind import ROLES, Decide, register
from secrun.sim.sensors.vision import inside, touching, vision
from secrun.spec import Role, Sensor

if TYPE_CHECKING:
    from secrun.sim.sensing import Sensing

#: The place's role index: its push is along world up.
_PLACE = ROLES.index(Role.PLACE)


@register(Sensor.FORCE)
def force(sensing: Sensing, row: int, a: int, b: int) -> Decide:
    """Touching (vision's) and pushing back; vision for a pair without the tool."""
    if a != 0:
        return vision(sensing, row, a, b)
    touches, pushes = touching(sensing, row, a, b), _pushes(sensing, b)

    def decide(data: mujoco.MjData, read: list[float]) -> bool:
        return touches(data, read) and pushes(data)

    return inside(sensing, row, a, b, decide) if sensing.inside[row] else decide


def _pushes(sensing: Sensing, role: int) -> Callable[[mujoco.MjData], bool]:
    """The wrist feels the object (or place) ``role`` pushing back along the pair axis by more than
    ``force``: a test of the data, with its own latch."""
    robot, obj, threshold = sensing.robot, sensing.objects[role], sensing.thresholds.force
    working_point, latch = sensing.working_point, PushLatch()

    def pushes(data: mujoco.MjData) -> bool:
        # No payload: a held object's weight pulls down, so it never counts as the place pushing up.
        f_env = robot.environment_force(data)
        if role == _PLACE:
            axis = np.array([0.0, 0.0, 1.0])
        else:
            assert obj is not None
            axis = working_point(data) - obj.position(data)
            norm = np.linalg.norm(axis)
            axis = axis / norm if norm > 1e-9 else np.array([0.0, 0.0, 1.0])
        push = float(f_env @ axis)
        # sensing.ticks is counted before the relations are read: it is this sense() call's.
        return latch.pushing(role, sensing.ticks, float(data.time), push, threshold)

    return pushes


__all__ = ("force",)
