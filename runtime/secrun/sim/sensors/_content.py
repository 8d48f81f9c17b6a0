"""Content (a liquid, which never collides), whatever the row's sensor.

Content is T with its container while it lies inside it, and T with the tool while the working point is
inside the volume; once a held tool's tip is in it, it counts as in until it is :data:`CONTENT_HYSTERESIS`
out of the volume. Content is no sensor kind: a row with a content role is decided here, by any sensor
(and seen exactly when its container is, :mod:`secrun.sim.visibility`).
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import mujoco
import numpy as np

from secrun.sim.sensors._kind import Decide

if TYPE_CHECKING:
    from secrun.sim.sensing import Sensing

#: Once a held tool's tip is in a liquid, it counts as in until it is this far out of the volume [m]: a tip
#: stirring along the surface or the wall would otherwise flick out and in for a single sample, which a
#: sensor's burst of noise beside it turns into a debounced exit.
CONTENT_HYSTERESIS = 0.002


class ContentRelation:
    """Whether a content role and another role touch; keeps, per content role, whether the tool's tip was
    in it at the last reading (the hysteresis), for every row and reader of one :class:`Sensing`."""

    def __init__(self, sensing: Sensing) -> None:
        self.sensing = sensing
        self._tip_in: dict[int, bool] = {}  # content role -> the tool's tip was in it at the last reading

    def __call__(self, data: mujoco.MjData, a: int, b: int) -> bool:
        sensing = self.sensing
        content, other = (a, b) if a in sensing.content else (b, a)
        volume, obj = sensing.objects[content], sensing.objects[other]
        assert volume is not None and obj is not None
        if other == 0:
            grow = CONTENT_HYSTERESIS if self._tip_in.get(content, False) else 0.0
            inside = volume.contains(data, sensing.working_point(data), grow)
            self._tip_in[content] = inside
            return inside
        if obj.kind == "container" and obj.inner_radius is not None:
            local = data.xmat[obj.body].reshape(3, 3).T @ (data.xpos[volume.body] - data.xpos[obj.body])
            return bool(np.hypot(local[0], local[1]) < obj.inner_radius and abs(local[2]) < obj.half_size[2])
        return False

    def decider(self, a: int, b: int) -> Decide:
        """The per-tick test of a row of roles ``a`` and ``b``, one of them content."""

        def decide(data: mujoco.MjData, read: list[float]) -> bool:
            return self(data, a, b)

        return decide


__all__ = ("CONTENT_HYSTERESIS", "ContentRelation")
