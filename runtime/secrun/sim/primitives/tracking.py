"""The joint reference a primitive drives toward a Cartesian pose: sent every control tick, IK every 80 ms
along a planned path and every 40 ms for a reactive one.

Why a velocity feed-forward: the controller's law τ = K(q_ref − q) − D q̇ + g damps the *absolute* joint
velocity, so a moving reference is followed with a lag of (D/K) q̇ (0.06–0.1 s on the LWR: 2–3 cm at
0.3 m/s). Commanding q_ref + (D/K) q̇_ref turns the law into K(q_ref − q) + D(q̇_ref − q̇), which tracks a
moving reference without that lag and is exactly the plain law once the reference stops.

Why IK is not solved every tick: one mink QP costs 100–200 µs in Python (the more after a 20 ms physics
step has cooled the caches), several physics steps' worth, while the whole runtime must stay within 1.3×
bare physics (bench/control_loop.py). The Cartesian reference and the controller's references run at the
control tick (50 Hz); the IK runs slower:

- a *planned* path (a move: its whole Cartesian reference is known at start) is solved at waypoints every
  PATH_IK_PERIOD (12.5 Hz, 2 cm apart at the default 0.25 m/s) and the joints are interpolated linearly
  between them. The interpolation runs slightly off the Cartesian reference's timing (a·Δt²/8 along the
  path, 0.8 mm at 1 m/s²): measured on put_on, pick_place, hide and push, the joint reference's TCP stays
  within 0.9–1.5 mm of the Cartesian reference (0.25 mm at 40 ms, 2–4.7 mm at 120 ms), while the arm itself
  follows within 3.8–4.4 mm at either period: the controller's tracking error dominates, not the IK rate;
- a *reactive* reference (exert: it depends on the measured force) is solved every REACTIVE_IK_PERIOD
  (25 Hz) and extrapolated in between with the last solve's joint velocity; exact at the constant speed of
  a guarded approach, and within a·Δt² (0.2 mm at the 0.1 m/s² of a saw stroke) otherwise.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from secrun.exceptions import PrimitiveError
from secrun.sim.ik import describe_pose
from secrun.sim.primitives.base import PrimitiveContext

#: Time between IK waypoints of a planned path [s] (12.5 Hz), rounded to whole control ticks.
PATH_IK_PERIOD = 0.08
#: Time between IK solves of a reactive reference [s] (25 Hz), rounded to whole control ticks.
REACTIVE_IK_PERIOD = 0.04


def ticks_per(period: float, dt: float) -> int:
    """Whole control ticks of ``dt`` in ``period`` (at least one)."""
    return max(1, round(period / dt))


@dataclass(frozen=True)
class CartesianPath:
    """A planned TCP reference, one sample per control tick.

    Attributes:
        positions: (n, 3) TCP positions [m]. rotations: (n, 3, 3) TCP rotations.
    """

    positions: np.ndarray
    rotations: np.ndarray

    def __len__(self) -> int:
        return len(self.positions)

    def then(self, other: CartesianPath) -> CartesianPath:
        """This path followed by ``other``."""
        return CartesianPath(
            np.concatenate((self.positions, other.positions)),
            np.concatenate((self.rotations, other.rotations)),
        )


class JointReference:
    """The arm's joint reference, stepped by IK toward Cartesian references and sent to the controller.

    Attributes:
        q: the joint reference [rad] (without the feed-forward lead).
        velocity: its joint velocity [rad/s], from the last two IK solves.
    """

    def __init__(self, ctx: PrimitiveContext, label: str) -> None:
        """Starts from the controller's current reference (so the command does not jump)."""
        self.ctx = ctx
        self.label = label
        self.q = np.asarray(ctx.controller.q_ref, dtype=float).copy()
        self.velocity = np.zeros_like(self.q)
        self._solved = self.q.copy()
        self._tick = 0  # ticks of reactive tracking since the last hold
        robot = ctx.robot
        self._lead = robot.damping / robot.stiffness
        self._lower, self._upper = robot.limits.lower, robot.limits.upper

    def tcp_pose(self) -> tuple[np.ndarray, np.ndarray]:
        """The TCP pose of the reference (Pinocchio forward kinematics)."""
        return self.ctx.robot.kinematics.tcp_pose(self.q)

    def solve(self, q_from: np.ndarray, pos: np.ndarray, rot: np.ndarray, period: float) -> np.ndarray:
        """One IK step from ``q_from`` toward the pose over ``period`` [s] (joint velocity limits hold).

        Raises:
            PrimitiveError: the IK QP has no solution; names the pose.
        """
        try:
            q = self.ctx.ik.step(q_from, pos, rot, period)
        except PrimitiveError as err:
            reason = str(err).removeprefix(f"{err.primitive}: ")
            raise PrimitiveError(self.label, reason, target=describe_pose(pos, rot)) from err
        self._solved = q
        return q

    def command(self, q: np.ndarray, velocity: np.ndarray) -> None:
        """Sends ``q`` with its velocity feed-forward to the controller (clipped into the joint limits)."""
        self.q, self.velocity = q, velocity
        # minimum(maximum()) rather than np.clip: the same result at a third of the cost on 7 values.
        lead = np.minimum(np.maximum(q + self._lead * velocity, self._lower), self._upper)
        self.ctx.controller.set_reference(lead, self.label)

    def track(self, pos: np.ndarray, rot: np.ndarray) -> None:
        """Moves a reactive reference toward the pose for one tick (IK every REACTIVE_IK_PERIOD).

        Raises:
            PrimitiveError: the IK QP has no solution; names the pose.
        """
        dt = self.ctx.dt
        every = ticks_per(REACTIVE_IK_PERIOD, dt)
        if self._tick % every == 0:
            period = every * dt
            solved = self._solved
            q = self.solve(solved, pos, rot, period)
            self.command(q, (q - solved) / period)
        else:
            self.command(np.clip(self.q + self.velocity * dt, self._lower, self._upper), self.velocity)
        self._tick += 1

    def stop(self) -> None:
        """Commands the current reference without lead (interrupted mid-motion: the arm stops where it is)."""
        self._solved = self.q.copy()
        self.hold()

    def hold(self) -> None:
        """Commands the last IK solution itself (no lead, no extrapolation): the arm comes to rest on it."""
        self.command(self._solved.copy(), np.zeros_like(self.q))
        self._tick = 0


class PathFollower:
    """Steps a planned :class:`CartesianPath`: IK at waypoints, joints interpolated linearly between them."""

    def __init__(self, reference: JointReference, path: CartesianPath) -> None:
        self.reference = reference
        self.path = path
        self.index = -1
        self._from_q, self._from_i = reference.q.copy(), -1
        self._to_q, self._to_i = self._from_q, -1

    @property
    def finished(self) -> bool:
        """True once the last sample has been commanded."""
        return self.index >= len(self.path) - 1

    def step(self) -> tuple[np.ndarray, np.ndarray]:
        """Commands the next sample's joint reference and returns that sample (position, rotation)."""
        self.index = i = min(self.index + 1, len(self.path) - 1)
        if i > self._to_i:
            self._from_q, self._from_i = self._to_q, self._to_i
            every = ticks_per(PATH_IK_PERIOD, self.reference.ctx.dt)
            self._to_i = min(self._from_i + every, len(self.path) - 1)
            period = (self._to_i - self._from_i) * self.reference.ctx.dt
            positions, rotations = self.path.positions, self.path.rotations
            self._to_q = self.reference.solve(
                self._from_q, positions[self._to_i], rotations[self._to_i], period
            )
        span = self._to_i - self._from_i
        delta = self._to_q - self._from_q
        self.reference.command(
            self._from_q + (i - self._from_i) / span * delta, delta / (span * self.reference.ctx.dt)
        )
        return self.path.positions[i], self.path.rotations[i]
