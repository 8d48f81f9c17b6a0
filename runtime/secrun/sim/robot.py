"""A robot as MuJoCo and Pinocchio both see it, bound to a compiled scene through its description
(:mod:`secrun.sim.assembly` puts the arm, its hand and its scene together).

A robot is a folder ``robots/NAME/``: its MJCF model, the scene that stands it on the table and the
description ``robot.yaml`` (:mod:`secrun.spec.robot`), which names the elements the runtime drives and
reads. The model file is the one source of truth for kinematics and inertias: MuJoCo loads it through the
scene and Pinocchio reads the same file with ``buildModelFromMJCF``. :class:`Robot` binds to a compiled
MuJoCo model (the scene, possibly with objects added) and gives the MuJoCo addresses of the robot's joints,
actuators and sensors plus Pinocchio kinematics, Jacobians and gravity torques in the world frame.

Frames: the world frame of the scene; the table top is the plane ``z = TABLE_TOP_Z`` and the robot's base
plate stands on it. The TCP site lies midway between the pad centres, its z axis along the approach
direction (out of the flange) and its y axis along the finger stroke.
"""

from __future__ import annotations

from dataclasses import dataclass

import mujoco
import numpy as np
import pinocchio as pin

from secrun.exceptions import RobotModelError
from secrun.sim.assembly import pinocchio_model
from secrun.spec.layout import TABLE_TOP_Z as TABLE_TOP_Z  # the plane objects stand on, re-exported
from secrun.spec.robot import RobotDescription, load_robot


@dataclass(frozen=True)
class JointLimits:
    """Limits of the arm joints, in the order of ``names``.

    Attributes:
        names: the arm joints, base to flange.
        lower: lower position limits [rad].
        upper: upper position limits [rad].
        velocity: velocity limits [rad/s].
        torque: torque limits [Nm] (the actuators' force range).
    """

    names: tuple[str, ...]
    lower: np.ndarray
    upper: np.ndarray
    velocity: np.ndarray
    torque: np.ndarray

    def violations(self, q: np.ndarray) -> list[str]:
        """Names each joint of ``q`` [rad] outside its position limits, with value and range in degrees."""
        if (
            (self.lower <= q) & (q <= self.upper)
        ).all():  # the case of every control tick, in two numpy calls
            return []
        out = []
        for name, qi, lo, hi in zip(self.names, q, self.lower, self.upper, strict=True):
            if not lo <= qi <= hi:
                out.append(
                    f"{name} = {np.degrees(qi):.1f} deg outside [{np.degrees(lo):.0f}, {np.degrees(hi):.0f}]"
                )
        return out


class Kinematics:
    """Pinocchio model of the robot read from its model file, placed at the robot's base pose.

    Configurations are the n arm angles [rad], optionally followed by the 2 finger positions [m] (they move
    no frame used here and, being symmetric, not the gravity torques; default half the home opening each).
    """

    def __init__(
        self,
        robot: RobotDescription | None = None,
        base_pos: np.ndarray | None = None,
        base_quat: np.ndarray | None = None,
    ) -> None:
        """Reads the model.

        Args:
            robot: the robot's description (default: the default robot); its model has no ``<include>``.
            base_pos: the base body's position in the world [m]; default the origin.
            base_quat: the base body's orientation in the world (w, x, y, z); default identity.

        Raises:
            RobotModelError: Pinocchio reads no joints or not the expected ones.
        """
        robot = robot or load_robot()
        hand = robot.gripper
        self.model = pinocchio_model(robot)
        names = tuple(self.model.names)[1:]
        expected = (*robot.arm.joints, *hand.fingers)
        if names != expected:
            raise RobotModelError(
                f"{robot.model_path}: Pinocchio read joints {names}, expected {expected} "
                "(an <include> makes Pinocchio read an empty model)"
            )
        world_T_base = pin.SE3.Identity()
        if base_pos is not None:
            world_T_base.translation = np.asarray(base_pos, dtype=float)
        if base_quat is not None:
            w, x, y, z = base_quat
            world_T_base.rotation = pin.Quaternion(w, x, y, z).toRotationMatrix()
        # Joint 1 hangs off the fixed base, so moving its placement moves the whole arm into the world frame.
        self.model.jointPlacements[1] = world_T_base * self.model.jointPlacements[1]
        self.data = self.model.createData()
        self.tcp_frame = self.model.getFrameId(hand.tcp)
        self.dof = len(robot.arm.joints)
        self._q = np.zeros(self.model.nq)
        self._q[self.dof :] = hand.home_opening / 2

    def _full(self, q: np.ndarray) -> np.ndarray:
        n = len(q)
        if n == self.model.nq:
            return np.asarray(q, dtype=float)
        if n != self.dof:
            raise ValueError(f"expected {self.dof} arm angles or {self.model.nq} joint values, got {n}")
        self._q[: self.dof] = q
        return self._q

    def tcp_pose(self, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Returns the TCP position [m] and rotation matrix in the world frame at configuration ``q``."""
        pin.forwardKinematics(self.model, self.data, self._full(q))
        placement = pin.updateFramePlacement(self.model, self.data, self.tcp_frame)
        return placement.translation.copy(), placement.rotation.copy()

    def tcp_jacobian(self, q: np.ndarray) -> np.ndarray:
        """Returns the 6×n TCP Jacobian [linear; angular] in world axes at the TCP point (arm columns)."""
        jac = pin.computeFrameJacobian(
            self.model, self.data, self._full(q), self.tcp_frame, pin.ReferenceFrame.LOCAL_WORLD_ALIGNED
        )
        return jac[:, : self.dof]

    def gravity(self, q: np.ndarray) -> np.ndarray:
        """Returns the n arm torques [Nm] that hold the robot (with hand, no payload) against gravity."""
        return pin.computeGeneralizedGravity(self.model, self.data, self._full(q))[: self.dof].copy()


def _require_id(model: mujoco.MjModel, kind: mujoco.mjtObj, name: str, robot: RobotDescription) -> int:
    idx = mujoco.mj_name2id(model, kind, name)
    if idx < 0:
        kind_name = kind.name.removeprefix("mjOBJ_").lower()
        raise RobotModelError(
            f"the MuJoCo model has no {kind_name} named {name!r}; is {robot.model_path.name} in it?"
        )
    return idx


class Robot:
    """The robot inside a compiled MuJoCo model: its names, addresses, limits and Pinocchio kinematics.

    Attributes:
        description: the robot's description (``robots/NAME/robot.yaml``).
        model: the compiled MuJoCo model it binds to.
        joint_ids, qpos_adr, qvel_adr: the arm joints' ids and their qpos / qvel addresses.
        finger_qpos_adr: qpos addresses of the two finger joints.
        ctrl_ids: the arm actuators' indices into ``data.ctrl``; ``gripper_ctrl``: the hand's.
        stiffness, damping: the arm actuators' K [Nm/rad] and D [Nm s/rad].
        left_touch_adr, right_touch_adr: ``data.sensordata`` indices of the pad touch sensors [N].
        wrist_force_adr, wrist_torque_adr: first of three ``sensordata`` indices each [N], [Nm] (site frame).
        wrist_site: id of the wrist sensor's site. gripper_mass: the hand's mass below the sensor [kg].
        hand_body: id of the hand's root body. left_bodies, right_bodies: ids of each finger's bodies, its
            pad's among them; finger_bodies: both.
        pad_geoms: ids of the left and right pad geoms.
        tcp_site: id of the TCP site. home: the home arm angles [rad]. limits: :class:`JointLimits`.
        kinematics: Pinocchio :class:`Kinematics` at this model's base pose.
    """

    def __init__(self, model: mujoco.MjModel, description: RobotDescription | None = None) -> None:
        """Binds to ``model``.

        Raises:
            RobotModelError: an element of the robot is missing or the actuators are not joint impedances.
        """
        desc = self.description = description or load_robot()
        arm, hand = desc.arm, desc.gripper
        wrist = hand.wrist
        obj = mujoco.mjtObj

        def require(kind: mujoco.mjtObj, name: str) -> int:
            return _require_id(model, kind, name, desc)

        self.model = model
        self.joint_ids = np.array([require(obj.mjOBJ_JOINT, n) for n in arm.joints])
        self.qpos_adr = model.jnt_qposadr[self.joint_ids].copy()
        self.qvel_adr = model.jnt_dofadr[self.joint_ids].copy()
        self.finger_qpos_adr = model.jnt_qposadr[[require(obj.mjOBJ_JOINT, n) for n in hand.fingers]]
        self._full_qpos_adr = np.concatenate((self.qpos_adr, self.finger_qpos_adr))  # Pinocchio's order
        self.ctrl_ids = np.array([require(obj.mjOBJ_ACTUATOR, n) for n in arm.actuators])
        self.gripper_ctrl = require(obj.mjOBJ_ACTUATOR, hand.actuator)
        self.stiffness = model.actuator_gainprm[self.ctrl_ids, 0].copy()
        self.damping = -model.actuator_biasprm[self.ctrl_ids, 2].copy()
        if not np.allclose(model.actuator_biasprm[self.ctrl_ids, 1], -self.stiffness) or np.any(
            self.stiffness <= 0
        ):
            raise RobotModelError(
                f"arm actuators {arm.actuators} must be joint impedances: gainprm K > 0, biasprm (0, -K, -D)"
            )
        sensor = {
            n: int(model.sensor_adr[require(obj.mjOBJ_SENSOR, n)])
            for n in (hand.left.touch, hand.right.touch, wrist.force, wrist.torque)
        }
        self.left_touch_adr, self.right_touch_adr = sensor[hand.left.touch], sensor[hand.right.touch]
        self.wrist_force_adr, self.wrist_torque_adr = sensor[wrist.force], sensor[wrist.torque]
        self.tcp_site = require(obj.mjOBJ_SITE, hand.tcp)
        self.wrist_site = require(obj.mjOBJ_SITE, wrist.site)
        self.hand_body = require(obj.mjOBJ_BODY, hand.body)
        self.left_bodies = np.array([require(obj.mjOBJ_BODY, n) for n in hand.left.bodies])
        self.right_bodies = np.array([require(obj.mjOBJ_BODY, n) for n in hand.right.bodies])
        self.finger_bodies = np.concatenate((self.left_bodies, self.right_bodies))
        self.pad_geoms = np.array([require(obj.mjOBJ_GEOM, p.geom) for p in (hand.left, hand.right)])
        self.gripper_mass = float(model.body_subtreemass[self.hand_body])
        self.home = np.array(arm.home, dtype=float)
        self.limits = JointLimits(
            names=arm.joints,
            lower=model.jnt_range[self.joint_ids, 0].copy(),
            upper=model.jnt_range[self.joint_ids, 1].copy(),
            velocity=np.array(arm.velocity_limits),
            torque=model.actuator_forcerange[self.ctrl_ids, 1].copy(),
        )
        self.base_body = require(obj.mjOBJ_BODY, arm.base)
        if model.body_parentid[self.base_body] != 0:
            raise RobotModelError(
                f"body {arm.base!r} must be a child of the world body to place Pinocchio's model"
            )
        self.kinematics = Kinematics(desc, model.body_pos[self.base_body], model.body_quat[self.base_body])

    @property
    def joint_names(self) -> tuple[str, ...]:
        """The arm joints, base to flange."""
        return self.description.arm.joints

    @property
    def max_opening(self) -> float:
        """The widest opening between the pads [m]."""
        return self.description.gripper.max_opening

    def in_base(self, data: mujoco.MjData, point: np.ndarray) -> np.ndarray:
        """A world point [m] in the base's frame (where the workspace is stated)."""
        rot = data.xmat[self.base_body].reshape(3, 3)
        return rot.T @ (np.asarray(point, dtype=float) - data.xpos[self.base_body])

    def q(self, data: mujoco.MjData) -> np.ndarray:
        """The arm angles [rad]."""
        return data.qpos[self.qpos_adr]

    def qdot(self, data: mujoco.MjData) -> np.ndarray:
        """The arm joint velocities [rad/s]."""
        return data.qvel[self.qvel_adr]

    def full_q(self, data: mujoco.MjData) -> np.ndarray:
        """Arm angles [rad] followed by the two finger positions [m], in Pinocchio's order."""
        return data.qpos[self._full_qpos_adr]

    def opening(self, data: mujoco.MjData) -> float:
        """The current opening between the pads [m]."""
        return float(data.qpos[self.finger_qpos_adr].sum())

    def fingers_touch(self, data: mujoco.MjData) -> bool:
        """True when a finger or a pad is in contact with anything, on any face."""
        bodies = self.model.geom_bodyid[data.contact.geom[: data.ncon]]
        return bool(np.isin(bodies, self.finger_bodies).any())

    def finger_contacts(self, data: mujoco.MjData) -> set[int]:
        """The bodies (not the hand's own) that a finger or a pad touches now, on any face."""
        pairs = self.model.geom_bodyid[data.contact.geom[: data.ncon]]
        mine = np.isin(pairs, self.finger_bodies)
        return {int(b) for b in pairs[mine[:, ::-1] & ~mine]}

    def touch(self, data: mujoco.MjData) -> tuple[float, float]:
        """Normal force on the left and right pad [N] (the touch sensors; 0 when nothing touches)."""
        return float(data.sensordata[self.left_touch_adr]), float(data.sensordata[self.right_touch_adr])

    def wrist_wrench(self, data: mujoco.MjData) -> tuple[np.ndarray, np.ndarray]:
        """Force [N] and torque [Nm] the flange applies to the hand, in the wrist sensor's site frame.

        They include the hand's own weight and inertia.
        """
        f, t = self.wrist_force_adr, self.wrist_torque_adr
        return data.sensordata[f : f + 3].copy(), data.sensordata[t : t + 3].copy()

    def environment_force(self, data: mujoco.MjData, payload: float = 0.0) -> np.ndarray:
        """The force [N] the environment applies to the hand, in the world frame: the wrist reading less the
        weight of the gripper and of ``payload`` [kg] it holds (quasi-static: the hand's inertia counts as
        environment while it accelerates).
        """
        force, _ = self.wrist_wrench(data)
        rot = data.site_xmat[self.wrist_site].reshape(3, 3)
        # The flange holds the gripper (and its payload) up: what is left over comes from outside.
        return -rot @ force - (self.gripper_mass + payload) * self.model.opt.gravity

    def environment_wrench(self, data: mujoco.MjData) -> np.ndarray:
        """What the environment applies to the hand, in the world frame: force [N] as
        :meth:`environment_force` (the gripper's weight removed) and torque [Nm] about the wrist sensor site,
        less the moment of that weight; ``[fx, fy, fz, tx, ty, tz]``."""
        _, torque = self.wrist_wrench(data)
        rot = data.site_xmat[self.wrist_site].reshape(3, 3)
        weight = self.gripper_mass * self.model.opt.gravity
        lever = data.subtree_com[self.hand_body] - data.site_xpos[self.wrist_site]
        return np.concatenate((self.environment_force(data), -rot @ torque - np.cross(lever, weight)))

    def tcp_pose(self, data: mujoco.MjData) -> tuple[np.ndarray, np.ndarray]:
        """TCP position [m] and rotation matrix in the world frame, as MuJoCo last computed them."""
        return data.site_xpos[self.tcp_site].copy(), data.site_xmat[self.tcp_site].reshape(3, 3).copy()
