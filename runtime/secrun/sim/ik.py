"""Inverse kinematics of the robot's TCP with mink (daqp), one-shot and differential.

The QP runs on an arm-only MuJoCo model compiled from the robot's own model file with the finger joints
removed (fingers, coupling, tendon and hand actuator deleted), placed at the scene's base pose. So free
objects in the scene and the fingers are never QP variables, and the QP has the arm's joints only.
Poses are in the world frame; rotations are 3×3 matrices whose columns are the TCP axes in world axes.
"""

from __future__ import annotations

import mink
import mujoco
import numpy as np

from secrun.exceptions import PrimitiveError
from secrun.sim.assembly import compile_model, robot_spec
from secrun.sim.robot import Robot
from secrun.spec.robot import Reach

#: Acceptance of a one-shot solve: position [m] and orientation [rad] residuals.
POSITION_TOLERANCE = 1e-3
ANGLE_TOLERANCE = np.radians(1.0)


def tcp_down(yaw: float = 0.0) -> np.ndarray:
    """The TCP rotation pointing straight down (tcp z = world −z), turned by ``yaw`` [rad] about world z.

    At yaw 0 the finger stroke (tcp y) runs along world y, as in the ``home`` pose.
    """
    c, s = np.cos(yaw), np.sin(yaw)
    rz = np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
    return rz @ np.diag([-1.0, 1.0, -1.0])


def arm_model(robot: Robot) -> mujoco.MjModel:
    """Compiles the arm-only model of ``robot`` (rigid fingers) at the robot's base pose."""
    desc = robot.description
    spec = robot_spec(desc)
    for key in list(spec.keys):
        spec.delete(key)  # their qpos would hold the fingers too
    spec.delete(spec.actuator(desc.gripper.actuator))
    for element in (*spec.equalities, *spec.tendons):
        spec.delete(element)
    for name in desc.gripper.fingers:
        spec.delete(spec.joint(name))
    spec.body(desc.arm.base).pos = robot.model.body_pos[robot.base_body]
    spec.body(desc.arm.base).quat = robot.model.body_quat[robot.base_body]
    return compile_model(spec)


def _rotation_angle(r_a: np.ndarray, r_b: np.ndarray) -> float:
    cos = (np.trace(r_a.T @ r_b) - 1.0) / 2.0
    return float(np.arccos(np.clip(cos, -1.0, 1.0)))


def describe_pose(pos: np.ndarray, rot: np.ndarray) -> str:
    """``TCP (x, y, z) m with tool axis (…) and stroke axis (…)``: a pose in words for messages.

    The tool axis (tcp z) says where the gripper points, the stroke axis (tcp y) how it is turned about it.
    """
    p = ", ".join(f"{v:.3f}" for v in pos)
    z, y = (", ".join(f"{v:.2f}" for v in np.asarray(rot)[:, i]) for i in (2, 1))
    return f"TCP ({p}) m with tool axis ({z}) and stroke axis ({y})"


class IK:
    """mink IK of the TCP: a frame task, a posture task toward ``home``, joint (and velocity) limits.

    Attributes:
        robot: the robot. model: the arm-only MuJoCo model the QP uses. configuration: mink's state of it.
    """

    def __init__(
        self, robot: Robot, posture_cost: float = 1e-3, damping: float = 1e-3, solver: str = "daqp"
    ) -> None:
        """Builds the arm-only model and the tasks.

        Args:
            robot: the robot, bound to the scene model.
            posture_cost: weight of staying near ``home`` (resolves the 7th DoF) against the frame task's 1.
            damping: Levenberg-Marquardt damping of the whole QP.
            solver: a qpsolvers name; daqp was the fastest measured here.
        """
        self.robot = robot
        self.model = arm_model(robot)
        self.configuration = mink.Configuration(self.model, robot.home)
        arm, tcp = robot.description.arm, robot.description.gripper.tcp
        self.frame_task = mink.FrameTask(tcp, "site", position_cost=1.0, orientation_cost=1.0, lm_damping=1.0)
        self.posture_task = mink.PostureTask(self.model, cost=posture_cost)
        self.posture_task.set_target(robot.home)
        self._tasks = [self.frame_task, self.posture_task]
        self._position_limit = mink.ConfigurationLimit(self.model)
        velocities = dict(zip(arm.joints, robot.limits.velocity, strict=True))
        self._limits = [self._position_limit]
        self._limits_with_velocity = [self._position_limit, mink.VelocityLimit(self.model, velocities)]
        self.damping = damping
        self.solver = solver
        self._site = mujoco.mj_name2id(self.model, mujoco.mjtObj.mjOBJ_SITE, tcp)
        data = self.configuration.data
        self._base = data.xpos[self.model.body(arm.base).id].copy()
        self._base_rot = data.xmat[self.model.body(arm.base).id].reshape(3, 3).copy()
        self._reach_check = arm.reach
        self._home_azimuth = self._azimuth(data.site_xpos[self._site])
        if arm.reach is not None:
            self._elbow = arm.reach.elbow
            self._elbow_limit = float(np.degrees(np.abs(self.model.joint(arm.reach.elbow).range).max()))
            self._fold, self._reach = self._wrist_range(arm.reach)
            self._shoulder = data.xpos[self.model.body(arm.reach.shoulder).id].copy()
            wrist = self.model.body(arm.reach.wrist).id
            self._wrist_to_tcp = float(np.linalg.norm(data.site_xpos[self._site] - data.xpos[wrist]))

    def _wrist_range(self, reach: Reach) -> tuple[float, float]:
        """The nearest and farthest the wrist centre comes to the shoulder [m], over the elbow's range.

        For the reasons of a miss: the shoulder-to-wrist distance is set by the elbow alone (the joints
        between turn about axes through both points), so sweeping the elbow with the others at home gives
        the folded minimum and the stretched reach."""
        elbow = self.model.joint(reach.elbow)
        shoulder, wrist = self.model.body(reach.shoulder).id, self.model.body(reach.wrist).id
        data = mujoco.MjData(self.model)
        data.qpos[:] = self.robot.home
        distances = []
        for angle in np.linspace(*self.model.jnt_range[elbow.id], 181):
            data.qpos[self.model.jnt_qposadr[elbow.id]] = angle
            mujoco.mj_kinematics(self.model, data)
            distances.append(float(np.linalg.norm(data.xpos[wrist] - data.xpos[shoulder])))
        return min(distances), max(distances)

    def why_unreachable(self, pos: np.ndarray, rot: np.ndarray) -> str | None:
        """The geometric reason no arm angles reach the pose, or None when the wrist distance is feasible (or
        the description states no reach to judge it by)."""
        if self._reach_check is None:
            return None
        wrist = np.asarray(pos) - self._wrist_to_tcp * np.asarray(rot)[:, 2]
        distance = float(np.linalg.norm(wrist - self._shoulder))
        if distance > self._reach:
            return (
                f"the wrist would be {distance:.3f} m from the shoulder; "
                f"stretched, the arm reaches {self._reach:.3f} m"
            )
        if distance < self._fold:
            return (
                f"the wrist would be {distance:.3f} m from the shoulder; the elbow {self._elbow} "
                f"(limit {self._elbow_limit:.0f} deg) "
                f"folds it no closer than {self._fold:.3f} m"
            )
        return None

    def tcp_pose(self, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """TCP position [m] and rotation in the world at arm angles ``q`` [rad] (MuJoCo, arm-only model)."""
        self.configuration.update(q)
        data = self.configuration.data
        return data.site_xpos[self._site].copy(), data.site_xmat[self._site].reshape(3, 3).copy()

    def residual(self, q: np.ndarray, pos: np.ndarray, rot: np.ndarray) -> tuple[float, float]:
        """How far the TCP at ``q`` misses the pose: position [m] and rotation angle [rad]."""
        self.configuration.update(q)
        return self._residual_now(np.asarray(pos), np.asarray(rot))

    def _set_target(self, pos: np.ndarray, rot: np.ndarray) -> None:
        self.frame_task.set_target(mink.SE3.from_rotation_and_translation(mink.SO3.from_matrix(rot), pos))

    def step(self, q_ref: np.ndarray, pos: np.ndarray, rot: np.ndarray, dt: float) -> np.ndarray:
        """One differential-IK step: the arm angles [rad] after moving from ``q_ref`` toward the pose for dt.

        Joint position and velocity limits hold. Meant for following a moving Cartesian reference at the
        control rate (e.g. ruckig at 50 Hz, dt = 0.02 s).

        Raises:
            PrimitiveError: the QP has no solution (e.g. ``q_ref`` outside the joint limits).
        """
        self.configuration.update(q_ref)
        self._set_target(pos, rot)
        try:
            v = mink.solve_ik(
                self.configuration,
                self._tasks,
                dt,
                self.solver,
                self.damping,
                limits=self._limits_with_velocity,
            )
        except mink.NoSolutionFound as err:
            raise PrimitiveError(
                "ik", f"no IK step toward {describe_pose(pos, rot)}: {err}", target=describe_pose(pos, rot)
            ) from err
        return self.configuration.integrate(v, dt)

    def solve(
        self,
        pos: np.ndarray,
        rot: np.ndarray,
        q_init: np.ndarray | None = None,
        label: str = "ik",
        max_iterations: int = 100,
    ) -> np.ndarray:
        """Arm angles [rad] within the joint limits that put the TCP at the pose (iterates to convergence).

        Args:
            pos: TCP position in the world [m].
            rot: TCP rotation in the world (use :func:`tcp_down` for a top grasp).
            q_init: where to start (default ``home``, clipped into the joint limits); the result stays near it
                on the redundant DoF. When the descent from there stalls short of a geometrically feasible
                pose, it restarts from ``home`` turned toward the target and from its mirror image.
            label: the primitive asking, for the error message.
            max_iterations: Gauss-Newton steps per descent before giving up.

        Raises:
            PrimitiveError: the best configuration still misses by more than 1 mm or 1°; the message names the
                target, the residual in mm and degrees, and the likely reason.
        """
        pos, rot = np.asarray(pos, dtype=float), np.asarray(rot, dtype=float)
        q_start = self.robot.home if q_init is None else np.asarray(q_init, dtype=float)
        # Only a seed: clip it, since ConfigurationLimit has no solution from outside the limits (a measured
        # q may sit a hair past one).
        q_start = np.clip(q_start, self.robot.limits.lower, self.robot.limits.upper)
        self._set_target(pos, rot)
        dp, da, q_best = self._descend(q_start, pos, rot, max_iterations)
        if (dp > POSITION_TOLERANCE or da > ANGLE_TOLERANCE) and self.why_unreachable(pos, rot) is None:
            # The QP is local: from a start facing away (a target behind the base) it stalls at a joint
            # limit although the pose is reachable. Restart from home turned toward the target, and mirrored.
            for seed in self._seeds_toward(pos):
                tried = self._descend(seed, pos, rot, max_iterations)
                if tried[0] + 0.1 * tried[1] < dp + 0.1 * da:
                    dp, da, q_best = tried
                if dp <= POSITION_TOLERANCE and da <= ANGLE_TOLERANCE:
                    break
        if dp <= POSITION_TOLERANCE and da <= ANGLE_TOLERANCE:
            return q_best
        target = describe_pose(pos, rot)
        raise PrimitiveError(
            label,
            f"cannot reach {target}: the closest pose misses by {dp * 1e3:.1f} mm "
            f"and {np.degrees(da):.1f} deg "
            f"({self._why(q_best, pos, rot)})",
            target=target,
        )

    def _descend(
        self, q_start: np.ndarray, pos: np.ndarray, rot: np.ndarray, max_iterations: int
    ) -> tuple[float, float, np.ndarray]:
        """Gauss-Newton from ``q_start`` toward the current target: best (position, angle residual, q)."""
        self.configuration.update(q_start)
        best = (*self._residual_now(pos, rot), np.array(q_start, dtype=float))
        for _ in range(max_iterations):
            try:
                # dt = 1 makes each QP a full Gauss-Newton step; ConfigurationLimit keeps q inside the limits.
                v = mink.solve_ik(
                    self.configuration, self._tasks, 1.0, self.solver, self.damping, limits=self._limits
                )
            except mink.NoSolutionFound:
                break
            self.configuration.integrate_inplace(v, 1.0)
            dp, da = self._residual_now(pos, rot)
            if dp + 0.1 * da < best[0] + 0.1 * best[1]:
                best = (dp, da, self.configuration.q.copy())
            if dp < 0.05 * POSITION_TOLERANCE and da < 0.05 * ANGLE_TOLERANCE:
                break
        return best

    def _residual_now(self, pos: np.ndarray, rot: np.ndarray) -> tuple[float, float]:
        """Position [m] and angle [rad] by which mink's current configuration misses the pose."""
        data = self.configuration.data
        position = float(np.linalg.norm(data.site_xpos[self._site] - pos))
        return position, _rotation_angle(data.site_xmat[self._site].reshape(3, 3), rot)

    def _azimuth(self, pos: np.ndarray) -> float:
        """The bearing of a world point about the base's vertical axis [rad]."""
        d = self._base_rot.T @ (np.asarray(pos) - self._base)
        return float(np.arctan2(d[1], d[0]))

    def _seeds_toward(self, pos: np.ndarray) -> list[np.ndarray]:
        """``home`` with the first joint turned toward ``pos``, and (when the description says how) its
        mirror image reaching over the shoulder."""
        lower, upper = self.robot.limits.lower, self.robot.limits.upper
        turned = self.robot.home.copy()
        turned[0] += np.angle(np.exp(1j * (self._azimuth(pos) - self._home_azimuth)))
        seeds = [np.clip(turned, lower, upper)]
        mirror = list(self.robot.description.arm.mirror)
        if mirror:
            # Negating the pitch joints the description names mirrors the arm through the first joint's axis.
            mirrored = turned.copy()
            mirrored[mirror] *= -1
            mirrored[0] = np.angle(np.exp(1j * (turned[0] + np.pi)))
            seeds.append(np.clip(mirrored, lower, upper))
        return seeds

    def _why(self, q: np.ndarray, pos: np.ndarray, rot: np.ndarray) -> str:
        geometric = self.why_unreachable(pos, rot)
        if geometric is not None:
            return geometric
        lim = self.robot.limits
        margin = np.radians(0.5)
        at_limit = [
            f"{name} at {np.degrees(qi):.0f} deg"
            for name, qi, lo, hi in zip(lim.names, q, lim.lower, lim.upper, strict=True)
            if qi < lo + margin or qi > hi - margin
        ]
        if at_limit:
            return "joint limits: " + ", ".join(at_limit)
        return "no convergence from the start configuration; try another q_init"
