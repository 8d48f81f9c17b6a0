"""What the hand primitives ``open``, ``close``, ``grasp`` and ``ungrasp`` share, on the tactile parallel
gripper (a shared part of the primitive files, not a primitive: its name starts with an underscore).

The gripper's actuator is a position servo on the pad opening (stiffness ``kp`` [N/m]) whose force limit
is the grip force on each pad. A grip force F is held by commanding the opening at contact minus F/kp, so
the servo presses with F (at most the actuator's force limit). Contact is judged by the pad touch sensors
only, as the real hand would: nothing is welded and nothing is read from the simulator's ground truth.

Each one checks that it did its part before the next output runs (its ``shortfall`` says what went
wrong): ``grasp`` that both pads hold the object, ``ungrasp`` that both let go, ``open`` and ``close`` that
the fingers moved (fingers blocked by something they meet, as in a box, did their part: they went as far
as there was room).
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from secrun.spec.primitive import Behaviour

if TYPE_CHECKING:
    from secrun.sim.primitives.base import PrimitiveContext


#: Speed at which grasp closes the commanded opening [m/s] (slow enough not to knock the object away).
CLOSING_SPEED = 0.1
#: The opening counts as reached within this [m].
OPENING_TOLERANCE = 0.001
#: Fingers count as stalled (blocked) when the opening changes slower than this [m/s] (a twentieth of
#: CLOSING_SPEED); a speed, so the judgement does not depend on the control tick.
STALL_SPEED = 0.005
#: How long [s] a condition must hold before a hand primitive counts it (pad forces ring for a few ms at
#: contact).
HOLD_TIME = 0.05
#: The longest a hand primitive runs [s] (fully open to closed takes about 1 s at CLOSING_SPEED).
HAND_TIMEOUT = 2.0
#: Opening left when a grasp has closed on nothing [m]: the pads have met.
CLOSED_ON_NOTHING = 0.002
#: ``open`` and ``close`` fell short when the fingers moved less than this toward a command this much
#: farther [m], and touch nothing (a locked drive); a hair of travel is not moving.
STUCK_TRAVEL = 0.001


class HandPrimitive(Behaviour):
    """A hand primitive: commands the opening each tick, times how long a finishing condition holds."""

    def __init__(self, ctx: PrimitiveContext, label: str) -> None:
        super().__init__(ctx)
        self.label = label
        self.command = 0.0
        self._elapsed = 0.0
        self._held = 0
        self._last_opening = 0.0
        self._done = False

    @property
    def opening(self) -> float:
        """The measured opening between the pads [m]."""
        return self.ctx.robot.opening(self.ctx.data)

    @property
    def touch(self) -> tuple[float, float]:
        """The left and right pad forces [N]."""
        return self.ctx.robot.touch(self.ctx.data)

    def _touching(self) -> tuple[bool, bool]:
        limit = self.ctx.thresholds.touch_force
        left, right = self.touch
        return left > limit, right > limit

    def start(self) -> None:
        self._last_opening = self.opening
        self.command = self._last_opening

    def _command(self, opening: float) -> None:
        self.command = min(max(opening, 0.0), self.ctx.robot.max_opening)
        self.ctx.controller.set_gripper(self.command)

    def _count(self, condition: bool) -> bool:
        """Counts consecutive ticks of ``condition``; True once it has held for HOLD_TIME."""
        self._held = self._held + 1 if condition else 0
        return self._held * self.ctx.dt >= HOLD_TIME - 1e-9

    def _stalled(self) -> bool:
        opening = self.opening
        stalled = abs(opening - self._last_opening) < STALL_SPEED * self.ctx.dt
        self._last_opening = opening
        return stalled

    def _tick(self) -> None:
        self._elapsed += self.ctx.dt

    def _forces(self) -> str:
        return ", ".join(
            f"{side} pad {f:.1f} N" for side, f in zip(("left", "right"), self.touch, strict=True)
        )

    def _check_moved(self, start: float, goal: float, verb: str) -> None:
        """Done: the fingers should have gone from ``start`` toward ``goal`` [m] unless something stopped
        them; a hand that did not move and touches nothing could not ``verb``."""
        opening = self.opening
        far = abs(goal - start) > 2 * STUCK_TRAVEL and abs(goal - opening) > 2 * STUCK_TRAVEL
        if far and abs(opening - start) < STUCK_TRAVEL and not self.ctx.robot.fingers_touch(self.ctx.data):
            self.shortfall = (
                f"could not {verb} the hand: the fingers stayed at {opening * 1e3:.1f} mm "
                f"(commanded {goal * 1e3:.1f} mm) and touch nothing"
            )

    @property
    def timed_out(self) -> bool:
        return self._elapsed >= HAND_TIMEOUT

    @property
    def done(self) -> bool:
        return self._done
