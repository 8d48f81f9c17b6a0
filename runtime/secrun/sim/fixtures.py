"""What every built scene holds ready for fault injection, and the switches that use it at run time.

Faults (:mod:`secrun.sim.faults`) change the running simulation without recompiling it: MuJoCo's model
and data arrays are writable between steps (``tests/sim/test_faults*.py`` exercise every such write).
Some changes need an element compiled in beforehand, so the scene builder adds, inactive and harmless:

- a **pin** per movable object: a weld to the world, off (``secrun_pin_<object>``); switched on, it holds
  the object where it is now (its relative pose is rewritten to the current one first, or the weld would
  pull the object back to where it was at compile time);
- a **lock** per arm joint and one on the fingers: a joint equality, off (``secrun_lock_<joint>``);
  switched on, the joint stays at its current angle or opening, like a brake;
- an **obstacle**: a mocap body with one box geom, parked far above the scene (``secrun_obstacle``),
  moved into place and sized when a fault needs something in the way. Its geom is in the robot's visual
  group, which the camera's ray casts ignore: the obstacle stops motion but hides nothing, so it changes
  no relation by itself.

Nothing here is a primitive: the robot still moves only through its controller. Each switch has its
opposite (``unpin``, ``unlock``, ``park_obstacle``, which also puts back the obstacle's compiled size), which
the faults call when they clear, so a transient fault is transient and a model reused in the same process is
clean again.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import mujoco
import numpy as np

from secrun.sim.objects import SceneObject
from secrun.spec.robot import RobotDescription

#: Names of the fixtures (the ``secrun_`` prefix is reserved: no scene object may take it).
PIN = "secrun_pin_{name}"
LOCK = "secrun_lock_{joint}"
OBSTACLE = "secrun_obstacle"


def lockable(robot: RobotDescription) -> tuple[str, ...]:
    """Joints a lock can hold: the arm's and the left finger (the right one follows it, coupled)."""
    return (*robot.arm.joints, robot.gripper.fingers[0])


#: Where the obstacle waits, world [m]: far above the scene, out of every camera's view.
OBSTACLE_PARKING = (0.0, 0.0, 20.0)
#: Where removed objects go, world [m]: beside one another, far from the scene; each is pinned there.
REMOVED_PARKING = (30.0, 0.0, 20.0)
#: The obstacle's geom group: the robot's visual group (rays see groups 0 and 1 only; viewers show 2).
OBSTACLE_GROUP = 2
#: Weld data: anchor (3), relative pose (position 3, quaternion 4), torque scale, and a spare slot.
_WELD_DATA = [0.0] * 10 + [1.0, 0.0]
#: Joint-equality data: polycoef (5) — a constant angle in slot 0 — and unused slots.
_LOCK_DATA = [0.0] * 12
#: Pins and locks are as stiff as the 1 ms step allows (MuJoCo's least time constant is two steps, its
#: greatest impedance 0.9999). MuJoCo's constraints are the softer the lighter the body, so the impedance
#: is at its maximum: then a 100 g cube gives under a millimetre to the arm's pull, less than the contact
#: margin.
STIFF_SOLREF = (0.002, 1.0)
STIFF_SOLIMP = (0.9999, 0.9999, 0.001, 0.5, 2.0)


def add_fixtures(spec: mujoco.MjSpec, movable: list[str], robot: RobotDescription) -> None:
    """Adds the inactive pins (one per body name in ``movable``), joint locks and the parked obstacle."""
    for name in movable:
        weld = spec.add_equality(
            name=PIN.format(name=name),
            type=mujoco.mjtEq.mjEQ_WELD,
            objtype=mujoco.mjtObj.mjOBJ_BODY,
            name1=name,
            active=False,
            solref=list(STIFF_SOLREF),
            solimp=list(STIFF_SOLIMP),
        )
        weld.data = _WELD_DATA
    for joint in lockable(robot):
        lock = spec.add_equality(
            name=LOCK.format(joint=joint),
            type=mujoco.mjtEq.mjEQ_JOINT,
            objtype=mujoco.mjtObj.mjOBJ_JOINT,
            name1=joint,
            active=False,
            solref=list(STIFF_SOLREF),
            solimp=list(STIFF_SOLIMP),
        )
        lock.data = _LOCK_DATA
    body = spec.worldbody.add_body(name=OBSTACLE, pos=list(OBSTACLE_PARKING), mocap=True)
    body.add_geom(
        name=OBSTACLE,
        type=mujoco.mjtGeom.mjGEOM_BOX,
        size=[0.05, 0.05, 0.005],
        group=OBSTACLE_GROUP,
        rgba=[0.9, 0.9, 0.95, 0.35],
        friction=[0.8, 0.005, 0.0001],
    )


@dataclass
class Fixtures:
    """The fixtures of one built scene, and the switches faults use (see the module docstring).

    Attributes:
        model, data: the scene's MuJoCo model and state.
        pins: equality id of each movable object's pin, by body id.
        locks: equality id of each lockable joint's lock, by joint name.
    """

    model: mujoco.MjModel
    data: mujoco.MjData
    pins: dict[int, int] = field(default_factory=dict)
    locks: dict[str, int] = field(default_factory=dict)
    _obstacle_body: int = -1
    _obstacle_geom: int = -1
    _mocap: int = -1
    _saved_obstacle: tuple[np.ndarray, float, np.ndarray] | None = None
    _removed: int = 0

    @classmethod
    def of(cls, model: mujoco.MjModel, data: mujoco.MjData) -> Fixtures:
        """Finds the fixtures :func:`add_fixtures` compiled into ``model``."""
        fixtures = cls(model, data)
        prefix = PIN.format(name="")
        for eq in range(model.neq):
            name = model.equality(eq).name
            if name.startswith(prefix) and model.eq_type[eq] == mujoco.mjtEq.mjEQ_WELD:
                fixtures.pins[int(model.eq_obj1id[eq])] = eq
        lock_prefix = LOCK.format(joint="")
        for eq in range(model.neq):
            name = model.equality(eq).name
            if name.startswith(lock_prefix) and model.eq_type[eq] == mujoco.mjtEq.mjEQ_JOINT:
                fixtures.locks[name.removeprefix(lock_prefix)] = eq
        fixtures._obstacle_body = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, OBSTACLE)
        fixtures._obstacle_geom = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_GEOM, OBSTACLE)
        if fixtures._obstacle_body >= 0:
            fixtures._mocap = int(model.body_mocapid[fixtures._obstacle_body])
        return fixtures

    # --- pins ---------------------------------------------------------------------------------------

    def can_pin(self, obj: SceneObject) -> bool:
        return obj.body in self.pins

    def pin(self, obj: SceneObject) -> None:
        """Holds ``obj`` where it is now (a weld to the world at its current pose)."""
        eq = self.pins[obj.body]
        pos, quat = self.data.xpos[obj.body], self.data.xquat[obj.body]
        rot = self.data.xmat[obj.body].reshape(3, 3)
        self.model.eq_data[eq][:3] = 0.0
        self.model.eq_data[eq][3:6] = -rot.T @ pos
        self.model.eq_data[eq][6:10] = (quat[0], -quat[1], -quat[2], -quat[3])
        self.data.eq_active[eq] = 1

    def unpin(self, obj: SceneObject) -> None:
        self.data.eq_active[self.pins[obj.body]] = 0

    # --- joint locks ----------------------------------------------------------------------------------

    def lock(self, joints: tuple[str, ...]) -> None:
        """Holds each joint at its current angle (or the fingers at their current opening)."""
        for joint in joints:
            eq = self.locks[joint]
            self.model.eq_data[eq][0] = self.data.qpos[self.model.joint(joint).qposadr[0]]
            self.data.eq_active[eq] = 1

    def unlock(self, joints: tuple[str, ...]) -> None:
        for joint in joints:
            self.data.eq_active[self.locks[joint]] = 0

    # --- the obstacle ---------------------------------------------------------------------------------

    @property
    def has_obstacle(self) -> bool:
        return self._mocap >= 0

    @property
    def obstacle_placed(self) -> bool:
        """Whether the obstacle is out of its parking place, in someone's way."""
        return self._saved_obstacle is not None

    def place_obstacle(self, centre: np.ndarray, rotation: np.ndarray, half_size: np.ndarray) -> None:
        """Puts the obstacle box (half extents ``half_size`` [m]) at ``centre`` with ``rotation`` (3x3)."""
        model, geom = self.model, self._obstacle_geom
        if self._saved_obstacle is None:
            self._saved_obstacle = (
                model.geom_size[geom].copy(),
                float(model.geom_rbound[geom]),
                model.geom_aabb[geom].copy(),
            )
        half = np.asarray(half_size, dtype=float)
        # Collision detection bounds a geom by its rbound and aabb: they must follow a new size.
        model.geom_size[geom] = half
        model.geom_rbound[geom] = float(np.linalg.norm(half))
        model.geom_aabb[geom] = np.concatenate((np.zeros(3), half))
        quat = np.zeros(4)
        mujoco.mju_mat2Quat(quat, np.asarray(rotation, dtype=float).reshape(9))
        self.data.mocap_pos[self._mocap] = centre
        self.data.mocap_quat[self._mocap] = quat
        mujoco.mj_kinematics(model, self.data)

    def park_obstacle(self) -> None:
        """Sends the obstacle back to its parking place, at its compiled size."""
        if self._mocap < 0:
            return
        self.data.mocap_pos[self._mocap] = OBSTACLE_PARKING
        self.data.mocap_quat[self._mocap] = (1.0, 0.0, 0.0, 0.0)
        if self._saved_obstacle is not None:
            size, rbound, aabb = self._saved_obstacle
            geom = self._obstacle_geom
            self.model.geom_size[geom], self.model.geom_rbound[geom] = size, rbound
            self.model.geom_aabb[geom] = aabb
            self._saved_obstacle = None

    def removed_spot(self) -> np.ndarray:
        """A parking place of its own for the next removed object, world [m]."""
        spot = np.array(REMOVED_PARKING) + np.array([2.0 * self._removed, 0.0, 0.0])
        self._removed += 1
        return spot


__all__ = (
    "LOCK",
    "lockable",
    "OBSTACLE",
    "OBSTACLE_GROUP",
    "OBSTACLE_PARKING",
    "PIN",
    "REMOVED_PARKING",
    "Fixtures",
    "add_fixtures",
)
