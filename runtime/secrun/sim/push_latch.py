"""The force relation's push, filtered and latched: a hand striking a rigid object is one touch, not many.

An impedance-controlled hand striking a rigid object bounces for a few tens of milliseconds; the raw wrist
force then dips under the threshold although the hand never left the object. So the push along the pair's
axis is low-pass filtered (time constant FORCE_TIME_CONSTANT) and thresholded with hysteresis (it ends
only below FORCE_RELEASE of the threshold). The filter restarts whenever the push was not read on the
previous ``sense()`` call (it is read only while the tool touches the object, so the tool had left it),
whatever the tick, or when more than FORCE_MEMORY has passed since (the filter has forgotten it anyway).
"""

from __future__ import annotations

import numpy as np

#: Low-pass time constant of the wrist force [s], and the fraction of ``force`` below which a push ends.
FORCE_TIME_CONSTANT = 0.02
FORCE_RELEASE = 0.5
#: The force filter forgets its state after this long without a read [s]: five time constants leave
#: under 1 % of it, so a restart is then exact. It only matters when ``sense()`` is called sporadically
#: (tests, a paused run); once per control tick (20 ms) the filter runs on while the previous call read.
FORCE_MEMORY = 5 * FORCE_TIME_CONSTANT


class PushLatch:
    """Per role, the filtered push and whether it counts as pushing, from one ``sense()`` call to the next."""

    def __init__(self) -> None:
        # role -> (the call that read it, time, filtered push, pushing)
        self._state: dict[int, tuple[int, float, float, bool]] = {}

    def pushing(self, role: int, call: int, now: float, push: float, threshold: float) -> bool:
        """Whether ``role`` pushes back now: ``push`` [N] read on ``sense()`` call ``call`` at sim time
        ``now``, against the action's ``force`` threshold [N]."""
        last = self._state.get(role)
        if last is None or last[0] != call - 1 or not 0.0 < now - last[1] <= FORCE_MEMORY:
            filtered, on = push, False
        else:
            alpha = 1.0 - np.exp(-(now - last[1]) / FORCE_TIME_CONSTANT)
            filtered, on = last[2] + alpha * (push - last[2]), last[3]
        on = filtered > threshold * (FORCE_RELEASE if on else 1.0)
        self._state[role] = (call, now, filtered, on)
        return on


__all__ = ("FORCE_MEMORY", "FORCE_RELEASE", "FORCE_TIME_CONSTANT", "PushLatch")
