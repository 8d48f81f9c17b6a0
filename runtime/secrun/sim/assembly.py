"""Putting a robot together: its arm, the hand it carries and its table scene, for MuJoCo and Pinocchio.

A robot's description (:mod:`secrun.spec.robot`) names its arm's MJCF, its scene and its hand. A hand in a
folder of its own is attached at the arm's flange: for MuJoCo by MjSpec attach, under the hand's own names;
for Pinocchio by ``appendModel``. Every composed spec gets the home keyframe from the description.
"""

from __future__ import annotations

import warnings
from pathlib import Path

import mujoco
import numpy as np
import pinocchio as pin

from secrun.exceptions import RobotModelError
from secrun.spec.robot import HOME_KEY, RobotDescription, load_robot


def _read_spec(path: Path) -> mujoco.MjSpec:
    if not path.is_file():
        raise RobotModelError(f"{path}: no such robot model or scene file")
    try:
        return mujoco.MjSpec.from_file(str(path))
    except ValueError as err:
        raise RobotModelError(f"{path}: MuJoCo cannot read it: {err}") from err


def compose(spec: mujoco.MjSpec, robot: RobotDescription) -> mujoco.MjSpec:
    """Completes a spec holding the robot's arm: attaches a separate hand at the flange (MjSpec attach: its
    bodies, sensors, tendon, equality and actuator come along under their own names) and adds the home
    keyframe (the description's arm angles, the hand at its home opening). Returns ``spec``."""
    hand = robot.gripper
    if robot.mount is not None:
        assert hand.model is not None
        source = _read_spec(Path(hand.model))
        arm_bodies = {b.name for b in spec.bodies}
        for body in (robot.mount.body, *robot.mount.excludes):
            if body not in arm_bodies:
                raise RobotModelError(f"{robot.model_path}: mount names body {body!r}, which the arm has not")
        if source.body(hand.body) is None:
            raise RobotModelError(f"{hand.model}: no body {hand.body!r}, the hand's root")
        spec.body(robot.mount.body).add_frame().attach_body(source.body(hand.body), "", "")
        for body in robot.mount.excludes:
            spec.add_exclude(bodyname1=body, bodyname2=hand.body)
    half = hand.home_opening / 2
    spec.add_key(
        name=HOME_KEY,
        qpos=[*robot.arm.home, half, half],
        ctrl=[*robot.arm.home, hand.home_opening],
    )
    return spec


def compile_model(spec: mujoco.MjSpec) -> mujoco.MjModel:
    """``spec.compile()`` of a robot's composed spec.

    A hand is attached under its own names (no prefix): the names the hand's description gives. MuJoCo
    warns then that such a spec may not save to XML correctly; secrun never saves one, so that warning
    alone is silenced.

    Raises:
        ValueError: MuJoCo refuses the spec (its message says why).
    """
    with warnings.catch_warnings():
        warnings.filterwarnings("ignore", "Attaching a spec with an empty prefix", UserWarning)
        return spec.compile()


def robot_spec(robot: RobotDescription | None = None) -> mujoco.MjSpec:
    """The robot alone (its arm and hand, no table), composed as :func:`compose` does."""
    robot = robot or load_robot()
    return compose(_read_spec(robot.model_path), robot)


def scene_spec(path: str | Path | None = None, *, robot: RobotDescription | None = None) -> mujoco.MjSpec:
    """Returns the editable MjSpec of the robot in its scene, to which a scene builder adds objects.

    Args:
        path: a scene file holding the robot's arm (default: the robot's own scene).
        robot: the robot (default: :func:`secrun.spec.robot.load_robot`'s default).

    Raises:
        RobotModelError: the file is missing or does not parse.
    """
    robot = robot or load_robot()
    return compose(_read_spec(Path(path) if path is not None else robot.scene_path), robot)


def load_scene(
    path: str | Path | None = None, *, robot: RobotDescription | None = None
) -> tuple[mujoco.MjModel, mujoco.MjData]:
    """Compiles a robot scene (default: the robot's own) and returns its model and data, reset to the
    robot's home keyframe."""
    robot = robot or load_robot()
    try:
        model = compile_model(scene_spec(path, robot=robot))
    except ValueError as err:
        raise RobotModelError(f"{path or robot.scene_path}: MuJoCo cannot compile it: {err}") from err
    data = mujoco.MjData(model)
    mujoco.mj_resetDataKeyframe(model, data, model.key(HOME_KEY).id)
    mujoco.mj_forward(model, data)
    return model, data


def pinocchio_model(robot: RobotDescription) -> pin.Model:
    """The arm's MJCF as Pinocchio reads it, with a separate hand appended at the flange's frame.

    Pinocchio's MJCF reader drops the sites of a body fixed to the world, as a hand file's root body is;
    the TCP site is added back as a frame where MuJoCo puts it (the hand's own spec says where)."""
    model = pin.buildModelFromMJCF(str(robot.model_path))
    if robot.mount is None:
        return model
    hand = robot.gripper
    assert hand.model is not None
    flange = model.getFrameId(robot.mount.body, pin.FrameType.BODY)
    combined = pin.appendModel(model, pin.buildModelFromMJCF(hand.model), flange, pin.SE3.Identity())
    site = _read_spec(Path(hand.model)).site(hand.tcp)
    w, x, y, z = site.quat
    placement = pin.SE3(pin.Quaternion(w, x, y, z).toRotationMatrix(), np.array(site.pos, dtype=float))
    root = combined.getFrameId(hand.body, pin.FrameType.BODY)
    parent = combined.frames[root]
    combined.addFrame(
        pin.Frame(hand.tcp, parent.parentJoint, root, parent.placement * placement, pin.FrameType.OP_FRAME)
    )
    return combined


__all__ = ("compile_model", "compose", "load_scene", "pinocchio_model", "robot_spec", "scene_spec")
