"""A jerk-limited straight-line Cartesian reference from ruckig, sampled at the control rate.

Two ruckig DoFs: the distance s travelled along the straight segment from the start to the goal position,
and the angle θ of the rotation from the start to the goal orientation about its fixed axis (the shortest
arc). Phase synchronisation makes θ a scaled copy of s's profile, so the orientation turns in step with the
position, and the limits hold on the Cartesian speed, acceleration and jerk themselves (not per axis).
"""

from __future__ import annotations

import mujoco
import numpy as np
from ruckig import InputParameter, OutputParameter, Result, Ruckig, Synchronization, Trajectory

#: Default limits of the TCP reference: linear [m/s, m/s², m/s³] and angular [rad/s, rad/s², rad/s³].
#: The jerk is low on purpose: a held object slips under a step in acceleration (tests/sim/test_grasp.py).
LINEAR_LIMITS = (0.25, 1.0, 5.0)
ANGULAR_LIMITS = (1.0, 3.0, 15.0)


def rotation_vector(rot: np.ndarray) -> np.ndarray:
    """The axis × angle [rad] of a rotation matrix (log map, through MuJoCo's quaternion routines)."""
    quat, rotvec = np.zeros(4), np.zeros(3)
    mujoco.mju_mat2Quat(quat, np.ascontiguousarray(rot, dtype=float).ravel())
    mujoco.mju_quat2Vel(rotvec, quat, 1.0)
    return rotvec


def rotation_matrix(rotvec: np.ndarray) -> np.ndarray:
    """The rotation matrix of an axis × angle vector (exp map)."""
    angle = float(np.linalg.norm(rotvec))
    if angle < 1e-12:
        return np.eye(3)
    quat, mat = np.zeros(4), np.zeros(9)
    mujoco.mju_axisAngle2Quat(quat, rotvec / angle, angle)
    mujoco.mju_quat2Mat(mat, quat)
    return mat.reshape(3, 3)


class CartesianLine:
    """A straight, jerk-limited TCP reference from a start pose to a goal pose, starting at rest.

    Attributes:
        pos, rot: the current reference (position [m], rotation matrix).
        speed: the current reference's speed along the line [m/s].
        duration: the whole motion's duration [s].
    """

    def __init__(
        self,
        start_pos: np.ndarray,
        start_rot: np.ndarray,
        goal_pos: np.ndarray,
        goal_rot: np.ndarray,
        dt: float,
        max_speed: float | None = None,
    ) -> None:
        """Plans the motion.

        Args:
            start_pos, start_rot: the pose it starts from (at rest).
            goal_pos, goal_rot: the pose it ends at (at rest).
            dt: the sampling period [s] (the control period).
            max_speed: TCP speed limit [m/s]; default 0.25.
        """
        self._start_pos = np.asarray(start_pos, dtype=float).copy()
        self._start_rot = np.asarray(start_rot, dtype=float).copy()
        delta = np.asarray(goal_pos, dtype=float) - self._start_pos
        length = float(np.linalg.norm(delta))
        self._direction = delta / length if length > 0 else np.zeros(3)
        rotvec = rotation_vector(self._start_rot.T @ goal_rot)
        angle = float(np.linalg.norm(rotvec))
        self._axis = rotvec / angle if angle > 0 else np.zeros(3)
        v, a, j = LINEAR_LIMITS
        if max_speed is not None:
            v = max_speed
        w, aa, jj = ANGULAR_LIMITS
        self._otg = Ruckig(2, dt)
        self._inp = InputParameter(2)
        self._out = OutputParameter(2)
        self._inp.synchronization = Synchronization.Phase
        self._inp.current_position = [0.0, 0.0]
        self._inp.current_velocity = [0.0, 0.0]
        self._inp.current_acceleration = [0.0, 0.0]
        self._inp.target_position = [length, angle]
        self._inp.target_velocity = [0.0, 0.0]
        self._inp.target_acceleration = [0.0, 0.0]
        self._inp.max_velocity = [v, w]
        self._inp.max_acceleration = [a, aa]
        self._inp.max_jerk = [j, jj]
        self.pos = self._start_pos.copy()
        self.rot = self._start_rot.copy()
        self.speed = 0.0
        self._finished = length == 0.0 and angle == 0.0
        self.duration = 0.0

    @property
    def finished(self) -> bool:
        """True once the reference has arrived at the goal (at rest)."""
        return self._finished

    def step(self) -> tuple[np.ndarray, np.ndarray]:
        """Advances the reference by one period and returns it (position, rotation)."""
        if self._finished:
            return self.pos, self.rot
        result = self._otg.update(self._inp, self._out)
        if result not in (Result.Working, Result.Finished):
            raise RuntimeError(f"ruckig failed: {result}")  # only on invalid limits, never on user input
        if self._out.new_calculation:
            self.duration = self._out.trajectory.duration
        self._out.pass_to_input(self._inp)
        distance, angle = self._out.new_position
        self.pos = self._start_pos + distance * self._direction
        self.speed = self._out.new_velocity[0]
        self.rot = self._start_rot @ rotation_matrix(self._axis * angle)
        self._finished = result == Result.Finished
        return self.pos, self.rot

    def samples(self) -> tuple[np.ndarray, np.ndarray]:
        """The whole motion, one sample per period after the start: positions (n, 3), rotations (n, 3, 3).

        The very samples :meth:`step` would return one call after another, computed at once: ruckig plans
        the trajectory offline and is read at the same times (its clock advances by the period on each
        update, and the update whose time passes the duration returns the goal and finishes), and the
        positions and rotations are evaluated for all samples in a few numpy calls rather than one
        exp map per sample (a move plans hundreds of them when it starts).
        """
        if self._finished:
            return np.empty((0, 3)), np.empty((0, 3, 3))
        trajectory = Trajectory(2)
        result = self._otg.calculate(self._inp, trajectory)
        if result not in (Result.Working, Result.Finished):
            raise RuntimeError(f"ruckig failed: {result}")  # only on invalid limits, never on user input
        self.duration = trajectory.duration
        dt = self._otg.delta_time
        times = dt * np.arange(1, int(self.duration // dt) + 2)
        distance, angle = np.array([trajectory.at_time(t)[0] for t in times]).T
        positions = self._start_pos + distance[:, None] * self._direction
        # Rodrigues' formula for all samples at once: R(θ) = I + sin θ K + (1 − cos θ) K², K = [axis]×.
        x, y, z = self._axis
        k = np.array([[0.0, -z, y], [z, 0.0, -x], [-y, x, 0.0]])
        turns = np.eye(3) + np.sin(angle)[:, None, None] * k + (1.0 - np.cos(angle))[:, None, None] * (k @ k)
        rotations = self._start_rot @ turns
        self.pos, self.rot, self.speed = positions[-1].copy(), rotations[-1].copy(), 0.0
        self._finished = True
        return positions, rotations
