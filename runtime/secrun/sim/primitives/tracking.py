"""The joint reference a primitive drives: one differential-IK step per control tick toward a Cartesian pose.

Why a velocity feed-forward: the controller's law τ = K(q_ref − q) − D q̇ + g damps the *absolute* joint
velocity, so a moving reference is followed with a lag of (D/K) q̇ (0.06–0.1 s on the LWR: 2–3 cm at
0.3 m/s). Commanding q_ref + (D/K) q̇_ref turns the law into K(q_ref − q) + D(q̇_ref − q̇), which tracks a
moving reference without that lag and is exactly the plain law once the reference stops.

Why IK every second tick: the mink QP costs 120–170 µs per call in Python, which at 100 Hz alone is about
0.5× bare physics (control_loop_prototype.md), while the whole runtime must stay within 2×. The Cartesian
reference and the controller still run at 100 Hz; between two solves (50 Hz) the joint reference is
extrapolated with the last solve's joint velocity, which misses the exact solution by about a·Δt² (0.1 mm at
1 m/s²), well below the controller's tracking error.
"""

from __future__ import annotations

import numpy as np

from secrun.exceptions import PrimitiveError
from secrun.sim.ik import describe_pose
from secrun.sim.primitives.base import PrimitiveContext

#: Control ticks per IK solve (2: IK at 50 Hz under a 100 Hz controller).
IK_EVERY = 2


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
        self._tick = 0
        robot = ctx.robot
        self._lead = robot.damping / robot.stiffness
        self._lower, self._upper = robot.limits.lower, robot.limits.upper

    def tcp_pose(self) -> tuple[np.ndarray, np.ndarray]:
        """The TCP pose of the reference (Pinocchio forward kinematics)."""
        return self.ctx.robot.kinematics.tcp_pose(self.q)

    def track(self, pos: np.ndarray, rot: np.ndarray) -> None:
        """Moves the reference toward the pose for one tick (an IK step every IK_EVERY ticks) and commands it.

        Raises:
            PrimitiveError: the IK QP has no solution; names the pose.
        """
        ctx = self.ctx
        if self._tick % IK_EVERY == 0:
            period = IK_EVERY * ctx.dt
            try:
                q = ctx.ik.step(self._solved, pos, rot, period)
            except PrimitiveError as err:
                raise PrimitiveError(self.label, str(err), target=describe_pose(pos, rot)) from err
            self.velocity = (q - self._solved) / period
            self._solved = self.q = q
        else:
            self.q = np.clip(self.q + self.velocity * ctx.dt, self._lower, self._upper)
        self._tick += 1
        lead = np.clip(self.q + self._lead * self.velocity, self._lower, self._upper)
        ctx.controller.set_reference(lead, self.label)

    def hold(self) -> None:
        """Commands the last IK solution itself (no lead, no extrapolation): the arm comes to rest on it."""
        self.q = self._solved.copy()
        self.velocity[:] = 0.0
        self._tick = 0
        self.ctx.controller.set_reference(self.q, self.label)
