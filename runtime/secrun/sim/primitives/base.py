"""What every simulated primitive is given (:class:`PrimitiveContext`), and the lifecycle it shares.

The MuJoCo world (sim/world.py) builds one :class:`SimPrimitive` per spec primitive of a state's output
list, runs them in order, and on every control tick calls ``step`` on the running one before it steps
the physics. A primitive never steps physics itself: it only sets references for the controller.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

import mujoco
import numpy as np

from secrun.sim.objects import SceneObject
from secrun.spec import Action, Position, Role, Thresholds
from secrun.spec.primitive import Behaviour

if TYPE_CHECKING:
    from secrun.sim.scene import BuiltScene


@dataclass
class PrimitiveContext:
    """What a primitive may use.

    Attributes:
        model, data: the MuJoCo model and data of the whole scene.
        robot: the secrun.sim.robot.Robot bound to ``model``.
        controller: the joint-impedance controller (its q_ref is what primitives set, via IK).
        ik: the IK solver on the arm-only model.
        objects: the scene objects by role (unbound roles absent).
        goal: the scene's goal point on the place, world [m], or None.
        home_tcp: the TCP pose at the robot's home keyframe (4x4, world).
        thresholds: the action's sensing thresholds.
        dt: the control period [s].
        rng: the run's random generator (seeded; draws the pose noise).
        positions: the action's named positions (``move: above_obj1`` looks its name up here).
        pose_noise: standard deviation [m] of the error on every object position a target is resolved
            from (0: exact; the ``noise`` perturbation sets it), drawn from ``rng``.
    """

    model: mujoco.MjModel
    data: mujoco.MjData
    robot: Any
    controller: Any
    ik: Any
    objects: Mapping[Role, SceneObject]
    goal: np.ndarray | None
    home_tcp: np.ndarray
    thresholds: Thresholds
    dt: float
    rng: np.random.Generator
    positions: Mapping[str, Position] = field(default_factory=dict)
    pose_noise: float = 0.0

    @classmethod
    def for_scene(
        cls, built: BuiltScene, controller: Any, action: Action, rng: np.random.Generator | None = None
    ) -> PrimitiveContext:
        """The context of a built scene running ``action`` (its thresholds and named positions).

        Args:
            built: the scene (secrun.sim.scene.build_scene), settled.
            controller: the controller driving ``built.data`` (secrun.sim.scene.settle returns one).
            action: the action being run.
            rng: the run's random generator (default: seeded with 0).
        """
        pos, rot = built.robot.kinematics.tcp_pose(built.robot.home)
        home = np.eye(4)
        home[:3, :3], home[:3, 3] = rot, pos
        return cls(
            built.model,
            built.data,
            built.robot,
            controller,
            built.ik,
            built.objects,
            built.goal,
            home,
            action.thresholds,
            controller.control_period,
            rng if rng is not None else np.random.default_rng(0),
            positions=action.positions,
        )


#: The lifecycle every behaviour shares; defined in the spec layer so that a primitive file, which holds
#: its model and its behaviour, imports without the simulation (secrun.spec.primitive).
SimPrimitive = Behaviour
