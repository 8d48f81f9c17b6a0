"""The simulated world: the LWR IV robot (MuJoCo + Pinocchio), its controller and IK."""

from secrun.sim.controller import Controller
from secrun.sim.ik import IK, tcp_down
from secrun.sim.robot import SCENE_XML, TABLE_TOP_Z, JointLimits, Kinematics, Robot, load_scene, scene_spec

__all__ = (
    "IK",
    "SCENE_XML",
    "TABLE_TOP_Z",
    "Controller",
    "JointLimits",
    "Kinematics",
    "Robot",
    "load_scene",
    "scene_spec",
    "tcp_down",
)
