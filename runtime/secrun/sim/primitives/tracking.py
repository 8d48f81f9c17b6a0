"""The joint reference a primitive drives: one differential-IK step per control tick toward a Cartesian pose.

Why a velocity feed-forward: the controller's law τ = K(q_ref − q) − D q̇ + g damps the *absolute* joint
velocity, so a moving reference is followed with a lag of (D/K) q̇ (0.06–0.1 s on the LWR: 2–3 cm at
0.3 m/s). Commanding q_ref + (D/K) q̇_ref turns the law into K(q_ref − q) + D(q̇_ref − q̇), which tracks a
moving reference without that lag and is exactly the plain law once the reference stops.
"""

from __future__ import annotations

import numpy as np

from secrun.exceptions import PrimitiveError
from secrun.sim.ik import describe_pose
from secrun.sim.primitives.base import PrimitiveContext


class JointReference:
    """The arm's joint reference, stepped by IK toward Cartesian references and sent to the controller.

    Attributes:
        q: the joint reference [rad] (without the feed-forward lead).
    """

    def __init__(self, ctx: PrimitiveContext, label: str) -> None:
        """Starts from the controller's current reference (so the command does not jump)."""
        self.ctx = ctx
        self.label = label
        self.q = np.asarray(ctx.controller.q_ref, dtype=float).copy()
        robot = ctx.robot
        self._lead = robot.damping / robot.stiffness
        self._lower, self._upper = robot.limits.lower, robot.limits.upper

    def tcp_pose(self) -> tuple[np.ndarray, np.ndarray]:
        """The TCP pose of the reference (Pinocchio forward kinematics)."""
        return self.ctx.robot.kinematics.tcp_pose(self.q)

    def track(self, pos: np.ndarray, rot: np.ndarray) -> None:
        """One IK step of the reference toward the pose, commanded with its velocity feed-forward.

        Raises:
            PrimitiveError: the IK QP has no solution; names the pose.
        """
        ctx = self.ctx
        try:
            q = ctx.ik.step(self.q, pos, rot, ctx.dt)
        except PrimitiveError as err:
            raise PrimitiveError(self.label, str(err), target=describe_pose(pos, rot)) from err
        lead = self._lead * (q - self.q) / ctx.dt
        self.q = q
        ctx.controller.set_reference(np.clip(q + lead, self._lower, self._upper), self.label)

    def hold(self) -> None:
        """Commands the reference itself (no lead): the arm comes to rest on it."""
        self.ctx.controller.set_reference(self.q, self.label)
