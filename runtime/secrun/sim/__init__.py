"""The simulated world: the robot (MuJoCo + Pinocchio, from its description), its controller and IK.

MuJoCo prints its warnings ("Nan, Inf or huge value in QACC ...") to stdout and appends them to
``MUJOCO_LOG.TXT`` in the working directory. secrun reads them from ``MjData.warning`` instead (a scene that
warns while it settles is a located ``mujoco-warning`` error), so importing the simulation silences that
channel: no file appears beside the user's actions, and no line comes between secrun's own.
"""

import mujoco

from secrun.sim.assembly import load_scene, scene_spec
from secrun.sim.controller import Controller
from secrun.sim.ik import IK, tcp_down
from secrun.sim.robot import TABLE_TOP_Z, JointLimits, Kinematics, Robot


def _quiet(message: str) -> None:
    """MuJoCo's warning callback: the message is read back from ``MjData.warning``, not printed."""


mujoco.set_mju_user_warning(_quiet)

__all__ = (
    "IK",
    "TABLE_TOP_Z",
    "Controller",
    "JointLimits",
    "Kinematics",
    "Robot",
    "load_scene",
    "scene_spec",
    "tcp_down",
)
