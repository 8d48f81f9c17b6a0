"""The hand primitives: ``open``, ``close``, ``grasp`` and ``ungrasp``, on the tactile parallel gripper.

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

from secrun.sim.primitives.base import PrimitiveContext, SimPrimitive
from secrun.sim.primitives.positions import held_object
from secrun.spec import Close, Grasp, Open, Ungrasp
from secrun.spec.hand import RELEASE_MARGIN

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


class HandPrimitive(SimPrimitive):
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


class OpenPrimitive(HandPrimitive):
    """``open``: to ``width`` (default fully); done when reached or when the fingers are blocked."""

    def __init__(self, spec: Open, ctx: PrimitiveContext) -> None:
        super().__init__(ctx, spec.label)
        widest = self.ctx.robot.max_opening
        self.width = widest if spec.width is None else min(spec.width, widest)
        self._from = 0.0

    def start(self) -> None:
        super().start()
        self._from = self.opening

    def step(self) -> None:
        self._tick()
        self._command(self.width)
        reached = abs(self.opening - self.width) < OPENING_TOLERANCE
        self._done = self._count(reached or self._stalled()) or self.timed_out
        if self._done:
            self._check_moved(self._from, self.width, "open")


class ClosePrimitive(HandPrimitive):
    """``close``: the pads together on nothing (a pushing or poking hand); done when closed or blocked."""

    def __init__(self, spec: Close, ctx: PrimitiveContext) -> None:
        super().__init__(ctx, spec.label)
        self._from = 0.0

    def start(self) -> None:
        super().start()
        self._from = self.opening

    def step(self) -> None:
        self._tick()
        self._command(0.0)
        self._done = self._count(self.opening < OPENING_TOLERANCE or self._stalled()) or self.timed_out
        if self._done:
            self._check_moved(self._from, 0.0, "close")


class GraspPrimitive(HandPrimitive):
    """``grasp``: close until both pads touch, then hold the grip force; done once both pads feel it.

    A grasp that closes on nothing (the pads meet, or the fingers stop with one pad or none touching)
    also ends, with :attr:`shortfall` saying what the pads felt: the monitor's postcondition failure then
    names the grasp as the cause and the tactile row (seed 002 §III case 2: expected T, observed N).
    """

    def __init__(self, spec: Grasp, ctx: PrimitiveContext) -> None:
        super().__init__(ctx, spec.label)
        model = ctx.model
        actuator = ctx.robot.gripper_ctrl
        self.stiffness = float(model.actuator_gainprm[actuator, 0])
        #: The grip force actually held [N]: the file's, within the actuator's force limit.
        self.force = min(spec.force, float(model.actuator_forcerange[actuator, 1]))
        self.contact_opening: float | None = None

    def step(self) -> None:
        self._tick()
        left, right = self._touching()
        if self.contact_opening is None:
            if left and right:
                self.contact_opening = self.opening
                self._command(self.contact_opening - self.force / self.stiffness)
            else:
                self._command(self.command - CLOSING_SPEED * self.ctx.dt)
                closed = self.opening < CLOSED_ON_NOTHING or (self.command == 0.0 and self._stalled())
                if closed or self.timed_out:
                    self._miss(left, right)
            return
        felt = min(self.touch) >= 0.5 * self.force
        self._done = self._count(felt) or self._elapsed >= HAND_TIMEOUT
        if self._done and not (left and right):
            self._miss(left, right)

    def stop(self) -> None:
        """Cut short (the tactile relation changed and the next state began) while closing on an object
        one pad already touches: squeeze from here with the grip force, rather than stop half-closed.
        The position servo closes on until both pads press the object; its force then holds the grip."""
        if self.contact_opening is None and not self.shortfall and any(self._touching()):
            self._command(self.opening - self.force / self.stiffness)

    def _miss(self, left: bool, right: bool) -> None:
        which = "no pad touches" if not (left or right) else "only one pad touches"
        self.shortfall = (
            f"closed on nothing: the fingers stopped at {self.opening * 1e3:.1f} mm and {which} "
            f"({self._forces()})"
        )
        self._done = True


class UngraspPrimitive(HandPrimitive):
    """``ungrasp``: open until neither pad touches, then a margin more; done once released and open.

    The margin stops short where the fingers' backs meet something besides what they let go of (the walls
    of a box the object was put in): pressing outward there would drag it along on the way up."""

    def __init__(self, spec: Ungrasp, ctx: PrimitiveContext) -> None:
        super().__init__(ctx, spec.label)
        self._released_body = -1

    def start(self) -> None:
        super().start()
        held = held_object(self.ctx)
        self._released_body = held.body if held is not None else -1
        self._command(self.opening + RELEASE_MARGIN)

    def step(self) -> None:
        self._tick()
        released = not any(self._touching())
        if released and self.ctx.robot.finger_contacts(self.ctx.data) - {self._released_body}:
            self._command(min(self.command, self.opening))  # met something: open no wider
        opened = self.opening > self.command - OPENING_TOLERANCE or self._stalled()
        self._done = self._count(released and opened) or self.timed_out
        if self._done and not released:
            which = "both pads still touch" if all(self._touching()) else "a pad still touches"
            self.shortfall = (
                f"could not open the hand: the fingers stayed at {self.opening * 1e3:.1f} mm "
                f"(commanded {self.command * 1e3:.1f} mm) and {which} ({self._forces()})"
            )
