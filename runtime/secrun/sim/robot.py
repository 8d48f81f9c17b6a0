"""The KUKA LWR IV with its tactile parallel gripper, as MuJoCo and Pinocchio both see it.

``robots/kuka_lwr4/lwr4.xml`` is the one source of truth: MuJoCo loads it through ``scene.xml`` and Pinocchio
reads the same file with ``buildModelFromMJCF``. :class:`Robot` binds to a compiled MuJoCo model (the scene,
possibly with objects added) and gives the MuJoCo addresses of the robot's joints, actuators and sensors
plus Pinocchio kinematics, Jacobians and gravity torques in the world frame.

Frames: the world frame of the scene; the table top is the plane ``z = TABLE_TOP_Z`` and the robot's base
plate stands on it at the origin. The ``tcp`` site lies midway between the pad centres, its z axis along the
approach direction (out of the flange) and its y axis along the finger stroke.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import mujoco
import numpy as np
import pinocchio as pin

from secrun.exceptions import RobotModelError
from secrun.paths import ROBOTS
from secrun.spec.layout import TABLE_TOP_Z as TABLE_TOP_Z  # the plane objects stand on, re-exported

#: The robot's model folder.
ROBOT_DIR: Path = ROBOTS / "kuka_lwr4"
#: Arm and gripper, read by MuJoCo and Pinocchio (never uses ``<include>``: Pinocchio would read nothing).
MODEL_XML: Path = ROBOT_DIR / "lwr4.xml"
#: The robot on its table, with floor, light and ``scene_camera``.
SCENE_XML: Path = ROBOT_DIR / "scene.xml"
#: Where objects may stand on the table, relative to the base [m]: x range, y range, maximum height.
#: x starts at 0.40 because a top grasp nearer the base folds the elbow (joint_a3, 120 deg) past its limit:
#: the wrist must stay 0.395 m from the shoulder. Above the far corners the stretched arm (0.79 m) ends the
#: reach at about 0.2 m height; tests/test_ik.py measures the coverage.
WORKSPACE_X: tuple[float, float] = (0.40, 0.70)
WORKSPACE_Y: tuple[float, float] = (-0.35, 0.35)
WORKSPACE_MAX_HEIGHT: float = 0.25

ARM_JOINTS: tuple[str, ...] = (
    "joint_a1",
    "joint_a2",
    "joint_e1",
    "joint_a3",
    "joint_a4",
    "joint_a5",
    "joint_a6",
)
ARM_ACTUATORS: tuple[str, ...] = tuple(name.replace("joint_", "motor_") for name in ARM_JOINTS)
FINGER_JOINTS: tuple[str, str] = ("left_finger", "right_finger")
#: The bodies of the fingers and their pads (the pads' sensors feel only their inner faces).
FINGER_BODIES: tuple[str, ...] = ("left_finger", "left_pad", "right_finger", "right_pad")
GRIPPER_ACTUATOR = "gripper"
TCP_SITE = "tcp"
BASE_BODY = "base"
HOME_KEY = "home"
LEFT_TOUCH, RIGHT_TOUCH = "left_touch", "right_touch"
WRIST_FORCE, WRIST_TORQUE = "wrist_force", "wrist_torque"
WRIST_SITE = "wrist_ft"
GRIPPER_BODY = "gripper"
CAMERA = "scene_camera"

#: Joint velocity limits [rad/s] (CEP joint_limits.yaml; MuJoCo has no joint velocity limit, the
#: trajectory generator and the differential IK enforce these).
VELOCITY_LIMITS: tuple[float, ...] = (1.9199, 1.9199, 2.2340, 2.2340, 3.5605, 3.2114, 3.2114)
#: Widest opening between the pads [m] (both finger joints at their 0.05 m limit).
GRIPPER_MAX_OPENING: float = 0.10


def scene_spec(path: str | Path = SCENE_XML) -> mujoco.MjSpec:
    """Returns the editable MjSpec of the robot in its scene, to which a scene builder adds objects.

    Args:
        path: a scene file holding the robot (default: ``robots/kuka_lwr4/scene.xml``).

    Raises:
        RobotModelError: the file is missing or does not parse.
    """
    path = Path(path)
    if not path.is_file():
        raise RobotModelError(f"{path}: no such robot scene file (expected e.g. {SCENE_XML})")
    try:
        return mujoco.MjSpec.from_file(str(path))
    except ValueError as err:
        raise RobotModelError(f"{path}: MuJoCo cannot read it: {err}") from err


def load_scene(path: str | Path = SCENE_XML) -> tuple[mujoco.MjModel, mujoco.MjData]:
    """Compiles a robot scene and returns its model and data, reset to the ``home`` keyframe."""
    try:
        model = scene_spec(path).compile()
    except ValueError as err:
        raise RobotModelError(f"{path}: MuJoCo cannot compile it: {err}") from err
    data = mujoco.MjData(model)
    mujoco.mj_resetDataKeyframe(model, data, _require_id(model, mujoco.mjtObj.mjOBJ_KEY, HOME_KEY))
    mujoco.mj_forward(model, data)
    return model, data


@dataclass(frozen=True)
class JointLimits:
    """Limits of the seven arm joints, in the order of :data:`ARM_JOINTS`.

    Attributes:
        lower: lower position limits [rad].
        upper: upper position limits [rad].
        velocity: velocity limits [rad/s].
        torque: torque limits [Nm] (the actuators' force range).
    """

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
        for name, qi, lo, hi in zip(ARM_JOINTS, q, self.lower, self.upper, strict=True):
            if not lo <= qi <= hi:
                out.append(
                    f"{name} = {np.degrees(qi):.1f} deg outside [{np.degrees(lo):.0f}, {np.degrees(hi):.0f}]"
                )
        return out


class Kinematics:
    """Pinocchio model of the robot read from :data:`MODEL_XML`, placed at the robot's base pose.

    Configurations are the 7 arm angles [rad], optionally followed by the 2 finger positions [m] (they move
    no frame used here and, being symmetric, not the gravity torques; default 0.045 each).
    """

    def __init__(
        self,
        model_xml: str | Path = MODEL_XML,
        base_pos: np.ndarray | None = None,
        base_quat: np.ndarray | None = None,
    ) -> None:
        """Reads the model.

        Args:
            model_xml: the robot MJCF (arm + gripper, no ``<include>``).
            base_pos: the base body's position in the world [m]; default the origin.
            base_quat: the base body's orientation in the world (w, x, y, z); default identity.

        Raises:
            RobotModelError: Pinocchio reads no joints or not the expected ones.
        """
        self.model = pin.buildModelFromMJCF(str(model_xml))
        names = tuple(self.model.names)[1:]
        if names != (*ARM_JOINTS, *FINGER_JOINTS):
            raise RobotModelError(
                f"{model_xml}: Pinocchio read joints {names}, expected {(*ARM_JOINTS, *FINGER_JOINTS)} "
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
        self.tcp_frame = self.model.getFrameId(TCP_SITE)
        self._q = np.zeros(self.model.nq)
        self._q[7:] = 0.045

    def _full(self, q: np.ndarray) -> np.ndarray:
        n = len(q)
        if n == self.model.nq:
            return np.asarray(q, dtype=float)
        if n != 7:
            raise ValueError(f"expected 7 arm angles or 9 joint values, got {n}")
        self._q[:7] = q
        return self._q

    def tcp_pose(self, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Returns the TCP position [m] and rotation matrix in the world frame at configuration ``q``."""
        pin.forwardKinematics(self.model, self.data, self._full(q))
        placement = pin.updateFramePlacement(self.model, self.data, self.tcp_frame)
        return placement.translation.copy(), placement.rotation.copy()

    def tcp_jacobian(self, q: np.ndarray) -> np.ndarray:
        """Returns the 6×7 TCP Jacobian [linear; angular] in world axes at the TCP point (arm columns)."""
        jac = pin.computeFrameJacobian(
            self.model, self.data, self._full(q), self.tcp_frame, pin.ReferenceFrame.LOCAL_WORLD_ALIGNED
        )
        return jac[:, :7]

    def gravity(self, q: np.ndarray) -> np.ndarray:
        """Returns the 7 arm torques [Nm] that hold the robot (with gripper, no payload) against gravity."""
        return pin.computeGeneralizedGravity(self.model, self.data, self._full(q))[:7].copy()


def _require_id(model: mujoco.MjModel, kind: mujoco.mjtObj, name: str) -> int:
    idx = mujoco.mj_name2id(model, kind, name)
    if idx < 0:
        kind_name = kind.name.removeprefix("mjOBJ_").lower()
        raise RobotModelError(
            f"the MuJoCo model has no {kind_name} named {name!r}; is {MODEL_XML.name} in it?"
        )
    return idx


class Robot:
    """The robot inside a compiled MuJoCo model: its names, addresses, limits and Pinocchio kinematics.

    Attributes:
        model: the compiled MuJoCo model it binds to.
        joint_ids, qpos_adr, qvel_adr: the arm joints' ids and their qpos / qvel addresses.
        finger_qpos_adr: qpos addresses of the two finger joints.
        ctrl_ids: the arm actuators' indices into ``data.ctrl``; ``gripper_ctrl``: the gripper's.
        stiffness, damping: the arm actuators' K [Nm/rad] and D [Nm s/rad].
        left_touch_adr, right_touch_adr: ``data.sensordata`` indices of the pad touch sensors [N].
        wrist_force_adr, wrist_torque_adr: first of three ``sensordata`` indices each [N], [Nm] (site frame).
        wrist_site: id of the ``wrist_ft`` site. gripper_mass: the gripper's mass below the sensor [kg].
        tcp_site: id of the ``tcp`` site. home: the ``home`` arm angles [rad]. limits: :class:`JointLimits`.
        kinematics: Pinocchio :class:`Kinematics` at this model's base pose.
    """

    def __init__(self, model: mujoco.MjModel, model_xml: str | Path = MODEL_XML) -> None:
        """Binds to ``model``.

        Raises:
            RobotModelError: an element of the robot is missing or the actuators are not joint impedances.
        """
        obj = mujoco.mjtObj
        self.model = model
        self.joint_ids = np.array([_require_id(model, obj.mjOBJ_JOINT, n) for n in ARM_JOINTS])
        self.qpos_adr = model.jnt_qposadr[self.joint_ids].copy()
        self.qvel_adr = model.jnt_dofadr[self.joint_ids].copy()
        self.finger_qpos_adr = model.jnt_qposadr[
            [_require_id(model, obj.mjOBJ_JOINT, n) for n in FINGER_JOINTS]
        ]
        self._full_qpos_adr = np.concatenate((self.qpos_adr, self.finger_qpos_adr))  # Pinocchio's order
        self.ctrl_ids = np.array([_require_id(model, obj.mjOBJ_ACTUATOR, n) for n in ARM_ACTUATORS])
        self.gripper_ctrl = _require_id(model, obj.mjOBJ_ACTUATOR, GRIPPER_ACTUATOR)
        self.stiffness = model.actuator_gainprm[self.ctrl_ids, 0].copy()
        self.damping = -model.actuator_biasprm[self.ctrl_ids, 2].copy()
        if not np.allclose(model.actuator_biasprm[self.ctrl_ids, 1], -self.stiffness) or np.any(
            self.stiffness <= 0
        ):
            raise RobotModelError(
                f"arm actuators {ARM_ACTUATORS} must be joint impedances: gainprm K > 0, biasprm (0, -K, -D)"
            )
        sensor = {
            n: model.sensor_adr[_require_id(model, obj.mjOBJ_SENSOR, n)]
            for n in (LEFT_TOUCH, RIGHT_TOUCH, WRIST_FORCE, WRIST_TORQUE)
        }
        self.left_touch_adr, self.right_touch_adr = int(sensor[LEFT_TOUCH]), int(sensor[RIGHT_TOUCH])
        self.wrist_force_adr, self.wrist_torque_adr = int(sensor[WRIST_FORCE]), int(sensor[WRIST_TORQUE])
        self.tcp_site = _require_id(model, obj.mjOBJ_SITE, TCP_SITE)
        self.wrist_site = _require_id(model, obj.mjOBJ_SITE, WRIST_SITE)
        self._gripper_body = _require_id(model, obj.mjOBJ_BODY, GRIPPER_BODY)
        self._finger_bodies = np.array([_require_id(model, obj.mjOBJ_BODY, n) for n in FINGER_BODIES])
        self.gripper_mass = float(model.body_subtreemass[self._gripper_body])
        self.home = model.key_qpos[_require_id(model, obj.mjOBJ_KEY, HOME_KEY), self.qpos_adr].copy()
        self.limits = JointLimits(
            lower=model.jnt_range[self.joint_ids, 0].copy(),
            upper=model.jnt_range[self.joint_ids, 1].copy(),
            velocity=np.array(VELOCITY_LIMITS),
            torque=model.actuator_forcerange[self.ctrl_ids, 1].copy(),
        )
        base = _require_id(model, obj.mjOBJ_BODY, BASE_BODY)
        if model.body_parentid[base] != 0:
            raise RobotModelError(
                f"body {BASE_BODY!r} must be a child of the world body to place Pinocchio's model"
            )
        self.kinematics = Kinematics(model_xml, model.body_pos[base], model.body_quat[base])

    @property
    def joint_names(self) -> tuple[str, ...]:
        """The arm joints, base to flange."""
        return ARM_JOINTS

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
        return bool(np.isin(bodies, self._finger_bodies).any())

    def touch(self, data: mujoco.MjData) -> tuple[float, float]:
        """Normal force on the left and right pad [N] (the touch sensors; 0 when nothing touches)."""
        return float(data.sensordata[self.left_touch_adr]), float(data.sensordata[self.right_touch_adr])

    def wrist_wrench(self, data: mujoco.MjData) -> tuple[np.ndarray, np.ndarray]:
        """Force [N] and torque [Nm] the flange applies to the gripper, in the ``wrist_ft`` site frame.

        They include the gripper's own weight and inertia (about 6.9 N at rest).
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
        :meth:`environment_force` (the gripper's weight removed) and torque [Nm] about the ``wrist_ft`` site,
        less the moment of that weight; ``[fx, fy, fz, tx, ty, tz]``."""
        _, torque = self.wrist_wrench(data)
        rot = data.site_xmat[self.wrist_site].reshape(3, 3)
        weight = self.gripper_mass * self.model.opt.gravity
        lever = data.subtree_com[self._gripper_body] - data.site_xpos[self.wrist_site]
        return np.concatenate((self.environment_force(data), -rot @ torque - np.cross(lever, weight)))

    def tcp_pose(self, data: mujoco.MjData) -> tuple[np.ndarray, np.ndarray]:
        """TCP position [m] and rotation matrix in the world frame, as MuJoCo last computed them."""
        return data.site_xpos[self.tcp_site].copy(), data.site_xmat[self.tcp_site].reshape(3, 3).copy()
