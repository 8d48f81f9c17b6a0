"""The KUKA LWR IV's own facts: its flange height, limits and README tables are the model's (what every
robot shares is in test_descriptions.py)."""

from __future__ import annotations

import re
from pathlib import Path

import mujoco
import numpy as np
import pinocchio as pin
import pytest

from secrun.exceptions import RobotModelError
from secrun.sim import Robot, load_scene, scene_spec
from secrun.sim.assembly import compile_model, robot_spec
from secrun.sim.robot import Kinematics
from secrun.spec.robot import load_robot

LWR = load_robot("kuka_lwr4")
MODEL_XML = LWR.model_path


def test_the_lwr_scene_has_its_own_named_elements() -> None:
    """Beyond what the description names: the flange site, the floor and the table."""
    model, _ = load_scene(robot=LWR)
    obj = mujoco.mjtObj
    named = {
        obj.mjOBJ_BODY: ("link_7",),
        obj.mjOBJ_GEOM: ("floor", "table_top"),
        obj.mjOBJ_SITE: ("left_touch", "right_touch", "attachment_site"),
    }
    missing = [(k.name, n) for k, names in named.items() for n in names if mujoco.mj_name2id(model, k, n) < 0]
    assert not missing


def test_straight_up_flange_is_at_1_1785() -> None:
    model, data = load_scene(robot=LWR)
    data.qpos[:] = 0
    mujoco.mj_kinematics(model, data)
    assert data.site("attachment_site").xpos == pytest.approx([0, 0, 1.1785], abs=1e-12)
    kin = Kinematics(LWR)
    flange = kin.model.getFrameId("attachment_site")
    pin.framesForwardKinematics(kin.model, kin.data, np.zeros(kin.model.nq))
    assert kin.data.oMf[flange].translation == pytest.approx([0, 0, 1.1785], abs=1e-12)


def test_limits_are_the_published_ones() -> None:
    """CentroEPiaggio/kuka-lwr: the URDF's ranges and efforts, joint_limits.yaml's speeds."""
    model, _ = load_scene(robot=LWR)
    lim = Robot(model).limits
    np.testing.assert_allclose(np.degrees(lim.upper), [170, 120, 170, 120, 170, 120, 170], atol=0.01)
    np.testing.assert_allclose(lim.lower, -lim.upper)
    np.testing.assert_allclose(np.degrees(lim.velocity), [110, 110, 128, 128, 204, 184, 184], atol=0.01)
    np.testing.assert_allclose(lim.torque, [176, 176, 100, 100, 100, 38, 38])


def test_a_scene_builder_can_add_a_free_body() -> None:
    spec = scene_spec()
    body = spec.worldbody.add_body(name="box", pos=[0.5, 0.0, 0.025])
    body.add_freejoint()
    body.add_geom(type=mujoco.mjtGeom.mjGEOM_BOX, size=[0.025] * 3, mass=0.3)
    model = compile_model(spec)
    robot = Robot(model)
    assert model.nq == 16 and robot.qpos_adr.tolist() == list(range(7))


def test_missing_scene_is_a_robot_model_error(tmp_path: Path) -> None:
    with pytest.raises(RobotModelError, match="no such robot model or scene file"):
        scene_spec(tmp_path / "scene.xml")


def test_a_model_without_the_gripper_is_a_robot_model_error() -> None:
    spec = robot_spec(LWR)
    spec.delete(spec.sensor("left_touch"))
    with pytest.raises(RobotModelError, match="no sensor named 'left_touch'"):
        Robot(compile_model(spec), LWR)


_NUMBER = r"[+−-]?[\d.]+(?:e-?\d+)?"


def _float(text: str) -> float:
    return float(text.strip().replace("−", "-").replace("+", ""))


def test_readme_kinematics_table_is_the_model() -> None:
    readme = (MODEL_XML.parent / "README.md").read_text()
    rows = re.findall(
        rf"^\| `(joint_\w+)` \| \w+ \| \S+ → (\S+) \| ({_NUMBER}) \| ([+−][xyz]) "
        r"\| ±(\d+) \| (\d+) \| (\d+) \|$",
        readme,
        flags=re.M,
    )
    model, _ = load_scene(robot=LWR)
    robot = Robot(model)
    assert [r[0] for r in rows] == list(robot.joint_names)
    for i, (joint, child, offset, axis, limit, velocity, torque) in enumerate(rows):
        j = model.joint(joint)
        assert model.body(j.bodyid[0]).name == child
        assert model.body_pos[j.bodyid[0]] == pytest.approx([0, 0, float(offset)])
        expected_axis = np.zeros(3)
        expected_axis["xyz".index(axis[1])] = 1.0 if axis[0] == "+" else -1.0
        np.testing.assert_array_equal(j.axis, expected_axis)
        assert np.degrees(robot.limits.upper[i]) == pytest.approx(float(limit), abs=0.01)
        assert np.degrees(robot.limits.velocity[i]) == pytest.approx(float(velocity), abs=0.01)
        assert robot.limits.torque[i] == float(torque)


def test_readme_mass_table_is_the_model() -> None:
    readme = (MODEL_XML.parent / "README.md").read_text()
    rows = re.findall(
        r"^\| ([\w/]+) \| ([\d.]+)(?: each)? \| \(([^)]+)\) \| ([^|]+) \| ([^|]+) \| [^|]+ \|$",
        readme,
        flags=re.M,
    )
    model = compile_model(robot_spec(LWR))  # arm and gripper alone: the scene's table has mass too
    checked = []
    for names, mass, com, diagonal, iyz in rows:
        bodies = ["left_finger", "right_finger"] if names == "left/right_finger" else [names]
        for side, body in zip((1.0, -1.0), bodies, strict=False):
            b = model.body(body)
            r = np.zeros(9)
            mujoco.mju_quat2Mat(r, b.iquat)
            r = r.reshape(3, 3)
            inertia = r @ np.diag(b.inertia) @ r.T  # back from MuJoCo's principal axes to the link frame
            expected = np.diag([_float(v) for v in diagonal.split(",")])
            expected[1, 2] = expected[2, 1] = _float(iyz)
            position = [_float(v.replace("±", "+" if side > 0 else "-")) for v in com.split(",")]
            assert b.mass[0] == pytest.approx(float(mass)), body
            assert b.ipos == pytest.approx(position), body
            np.testing.assert_allclose(inertia, expected, atol=1e-9, err_msg=body)
            checked.append(body)
    assert sorted(checked) == sorted(model.body(i).name for i in range(model.nbody) if model.body_mass[i] > 0)
