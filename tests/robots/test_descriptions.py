"""Every robot on disk: its description loads, names what its model has, states the model's own numbers,
and its scene holds home with MuJoCo and Pinocchio agreeing; and the runtime names no robot's part."""

from __future__ import annotations

import ast
import re
import shutil
from pathlib import Path

import mujoco
import numpy as np
import pytest

from secrun.exceptions import RobotModelError, SpecError
from secrun.paths import ROBOTS
from secrun.sim import Controller, Robot, load_scene
from secrun.sim.primitives.positions import yaw_of
from secrun.spec.positions import BUILTIN_POSITIONS
from secrun.spec.robot import (
    DESCRIPTION_FILE,
    HANDS,
    HOME_KEY,
    RobotDescription,
    load_robot,
    load_robot_file,
    robot_names,
)

ROBOT_NAMES = robot_names()
RUNTIME = Path(__file__).resolve().parents[2] / "runtime" / "secrun"
#: The one module that may name a robot: the description's loader (it holds the default's name).
LOADER = RUNTIME / "spec" / "robot.py"


def test_every_robot_folder_has_a_description() -> None:
    folders = sorted(p.name for p in ROBOTS.iterdir() if p.is_dir() and p != HANDS)
    assert ROBOT_NAMES and folders == ROBOT_NAMES


@pytest.fixture(params=ROBOT_NAMES)
def description(request: pytest.FixtureRequest) -> RobotDescription:
    return load_robot(request.param)


def test_the_description_is_named_after_its_folder(description: RobotDescription) -> None:
    assert description.folder.name == description.name


def test_every_element_the_description_names_is_in_the_model(description: RobotDescription) -> None:
    model, _ = load_scene(robot=description)
    obj = mujoco.mjtObj
    arm, hand = description.arm, description.gripper
    wrist = hand.wrist
    reach = (arm.reach.shoulder, arm.reach.wrist) if arm.reach is not None else ()
    named = {
        obj.mjOBJ_BODY: (arm.base, *reach, hand.body, *hand.left.bodies, *hand.right.bodies),
        obj.mjOBJ_JOINT: (*arm.joints, *([arm.reach.elbow] if arm.reach else []), *hand.fingers),
        obj.mjOBJ_ACTUATOR: (*arm.actuators, hand.actuator),
        obj.mjOBJ_GEOM: (hand.left.geom, hand.right.geom),
        obj.mjOBJ_SITE: (hand.tcp, wrist.site),
        obj.mjOBJ_SENSOR: (hand.left.touch, hand.right.touch, wrist.force, wrist.torque),
        obj.mjOBJ_CAMERA: (description.camera,),
        obj.mjOBJ_KEY: (HOME_KEY,),
    }
    missing = [(k.name, n) for k, names in named.items() for n in names if mujoco.mj_name2id(model, k, n) < 0]
    assert not missing
    # The arm's joints are its actuators' joints, in order; the pads belong to their fingers.
    for joint, actuator in zip(arm.joints, arm.actuators, strict=True):
        assert model.joint(model.actuator(actuator).trnid[0]).name == joint
    for pad in (hand.left, hand.right):
        assert model.body(model.geom(pad.geom).bodyid[0]).name in pad.bodies


def test_the_hands_numbers_are_the_models(description: RobotDescription) -> None:
    model, data = load_scene(robot=description)
    robot = Robot(model, description)
    hand = description.gripper
    fingers = [model.joint(name) for name in hand.fingers]
    assert sum(float(f.range[1]) for f in fingers) == pytest.approx(hand.max_opening)
    assert robot.opening(data) == pytest.approx(hand.home_opening)
    tcp, rot = robot.tcp_pose(data)
    assert rot[2, 2] == pytest.approx(-1.0, abs=1e-6), "the TCP points down at home"
    assert yaw_of(rot) == pytest.approx(description.arm.home_yaw, abs=1e-3)  # home written to 1e-4 rad
    for side in (hand.left, hand.right):
        pad = model.geom(side.geom)
        assert pad.type[0] == mujoco.mjtGeom.mjGEOM_BOX
        assert pad.size[0] == pytest.approx(hand.pad_half_width)
        assert 2 * pad.size[1] == pytest.approx(hand.pad_thickness)
        lowest = data.geom_xpos[pad.id][2] - pad.size[2]
        assert tcp[2] - lowest == pytest.approx(hand.pad_below_tcp, abs=1e-6)
    # Nothing of the hand reaches lower than the pads, nor outside its footprint about the TCP.
    for g in np.flatnonzero(np.isin(model.geom_bodyid, robot.finger_bodies)):
        lo = data.geom_xpos[g] - np.abs(data.geom_xmat[g].reshape(3, 3)) @ model.geom_size[g]
        assert tcp[2] - lo[2] <= hand.pad_below_tcp + 1e-6, model.geom(g).name

    # The palm's lower face: the lowest point of the hand's own geoms (beside the fingers').
    def low_end(g: int) -> float:
        half = model.geom_size[g]
        if model.geom_type[g] == mujoco.mjtGeom.mjGEOM_CYLINDER:
            half = half[[0, 0, 1]]  # radius, radius, half height
        return float((data.geom_xpos[g] - np.abs(data.geom_xmat[g].reshape(3, 3)) @ half)[2])

    lowest = min(low_end(g) for g in np.flatnonzero(model.geom_bodyid == model.body(hand.body).id))
    assert lowest - tcp[2] == pytest.approx(hand.palm_above_tcp, abs=1e-6)


def test_the_velocity_limits_are_one_per_joint(description: RobotDescription) -> None:
    model, _ = load_scene(robot=description)
    robot = Robot(model, description)
    assert len(robot.limits.velocity) == len(robot.joint_names) == len(robot.home)


MIRRORED = [name for name in ROBOT_NAMES if load_robot(name).arm.mirror]


@pytest.mark.parametrize("name", MIRRORED)
def test_mirroring_the_arm_leaves_the_tcp_where_it_was(name: str) -> None:
    """The description's ``mirror`` joints, negated with the first joint turned half round, reach the same
    TCP pose from the other side: the IK's second start (a robot that states none has one start)."""
    description = load_robot(name)
    model, data = load_scene(robot=description)
    robot = Robot(model, description)
    kin = robot.kinematics
    rng = np.random.default_rng(7)
    for _ in range(20):
        q = rng.uniform(robot.limits.lower, robot.limits.upper) * 0.5
        mirrored = q.copy()
        mirrored[list(description.arm.mirror)] *= -1
        mirrored[0] += np.pi
        np.testing.assert_allclose(kin.tcp_pose(mirrored)[0], kin.tcp_pose(q)[0], atol=1e-9)


def test_the_scene_holds_home_for_2s_without_warnings(description: RobotDescription) -> None:
    model, data = load_scene(robot=description)
    robot = Robot(model, description)
    assert model.opt.timestep == 0.001
    assert model.opt.cone == mujoco.mjtCone.mjCONE_ELLIPTIC
    controller = Controller(robot, data)
    controller.run(2.0)
    assert [w.number for w in data.warning] == [0] * len(data.warning)
    assert np.abs(robot.q(data) - robot.home).max() < 1e-3
    assert robot.touch(data) == (0.0, 0.0)
    assert data.ncon == 0, "the robot touches something while holding home"


def test_mujoco_and_pinocchio_agree_at_100_random_configurations(description: RobotDescription) -> None:
    model, data = load_scene(robot=description)
    robot = Robot(model, description)
    kin = robot.kinematics
    rng = np.random.default_rng(2024)
    jacp, jacr = np.zeros((3, model.nv)), np.zeros((3, model.nv))
    finger_range = model.jnt_range[[model.joint(n).id for n in description.gripper.fingers]]
    for _ in range(100):
        data.qpos[robot.qpos_adr] = rng.uniform(robot.limits.lower, robot.limits.upper)
        data.qpos[robot.finger_qpos_adr] = rng.uniform(finger_range[:, 0], finger_range[:, 1])
        data.qvel[:] = 0
        mujoco.mj_forward(model, data)
        q = robot.full_q(data)
        pos, rot = kin.tcp_pose(q)
        mj_pos, mj_rot = robot.tcp_pose(data)
        np.testing.assert_allclose(pos, mj_pos, atol=1e-9)
        np.testing.assert_allclose(rot, mj_rot, atol=1e-9)
        mujoco.mj_jacSite(model, data, jacp, jacr, robot.tcp_site)
        np.testing.assert_allclose(kin.tcp_jacobian(q), np.vstack((jacp, jacr))[:, robot.qvel_adr], atol=1e-9)
        # At rest qfrc_bias is MuJoCo's gravity torque.
        np.testing.assert_allclose(kin.gravity(q), data.qfrc_bias[robot.qvel_adr], atol=1e-9)


FOLDERS = [ROBOTS / name for name in ROBOT_NAMES] + sorted(p for p in HANDS.iterdir() if p.is_dir())


@pytest.mark.parametrize("folder", FOLDERS, ids=[str(p.relative_to(ROBOTS)) for p in FOLDERS])
def test_the_readme_example_runs(folder: Path) -> None:
    readme = folder / "README.md"
    blocks = re.findall(r"```python\n(.*?)```", readme.read_text(), flags=re.S)
    assert blocks, f"{readme}: no python example"
    for block in blocks:
        exec(compile(block, str(readme), "exec"), {})


# --- the runtime knows robots only through their descriptions --------------------------------------------


def _description_values(description: RobotDescription) -> tuple[set[str], set[float]]:
    """Every name a description gives (and its robot's folder name), and its distinctive numbers: those
    with three or more significant digits (0.1 or 0.25 are everyone's numbers; 1.9199 rad/s is the LWR's)."""
    names: set[str] = {description.name}
    numbers: set[float] = set()

    def walk(value: object) -> None:
        if isinstance(value, str):
            names.add(value)
        elif isinstance(value, bool):
            return
        elif isinstance(value, int | float):
            if len(f"{abs(float(value)):.6g}".replace(".", "").strip("0")) >= 3:
                numbers.add(float(value))
        elif isinstance(value, dict):
            for v in value.values():
                walk(v)
        elif isinstance(value, list | tuple):
            for v in value:
                walk(v)

    data = description.model_dump(exclude={"description", "model", "scene"})
    walk(data)
    # Words of the formats, not parts of a robot: the hand's kind, and the action files' own ``home``
    # position (a robot's home keyframe may share its name).
    names -= {"parallel", *BUILTIN_POSITIONS}
    return names, numbers


def _literals(path: Path) -> list[tuple[int, object]]:
    """The string and number literals of a module, docstrings and comments aside."""
    tree = ast.parse(path.read_text())
    docstrings = {
        id(node.body[0].value)
        for node in ast.walk(tree)
        if isinstance(node, ast.Module | ast.ClassDef | ast.FunctionDef | ast.AsyncFunctionDef)
        and node.body
        and isinstance(node.body[0], ast.Expr)
        and isinstance(node.body[0].value, ast.Constant)
    }
    return [
        (node.lineno, node.value)
        for node in ast.walk(tree)
        if isinstance(node, ast.Constant) and id(node) not in docstrings and not isinstance(node.value, bool)
    ]


@pytest.mark.parametrize("name", ROBOT_NAMES)
def test_no_module_of_the_runtime_names_a_robots_part_or_states_its_numbers(name: str) -> None:
    names, numbers = _description_values(load_robot(name))
    found = []
    for path in sorted(RUNTIME.rglob("*.py")):
        if path == LOADER:
            continue
        for line, value in _literals(path):
            named = isinstance(value, str) and value in names
            stated = isinstance(value, int | float) and float(value) in numbers
            if named or stated:
                found.append(f"{path.relative_to(RUNTIME)}:{line}: {value!r}")
    assert not found, "the runtime names the robot's parts or numbers outside its description:\n" + "\n".join(
        found
    )


# --- a broken description is a located error ----------------------------------------------------------


def _broken(tmp_path: Path, file: str, old: str, new: str) -> Path:
    """A copy of robots/ with one edit in ``file`` (a path inside it); returns the first robot's
    description in the copy."""
    shutil.copytree(ROBOTS, tmp_path / "robots")
    path = tmp_path / "robots" / file
    text = path.read_text()
    assert old in text, old
    path.write_text(text.replace(old, new, 1))
    return tmp_path / "robots" / ROBOT_NAMES[0] / DESCRIPTION_FILE


HAND_FILE = "hands/tactile_gripper/hand.yaml"


@pytest.mark.parametrize(
    ("file", "old", "new", "expected"),
    [
        (HAND_FILE, "max_opening:", "max_openin:", r"hand\.yaml:\d+:\d+: .*max_openin"),
        (HAND_FILE, "kind: parallel", "kind: three_finger", r"hand\.yaml:\d+:\d+: .*kind"),
        (HAND_FILE, "model: ", "model: missing_", r"hand\.yaml:\d+:\d+: missing-file: .*missing_"),
        (
            f"{ROBOT_NAMES[0]}/{DESCRIPTION_FILE}",
            "model: ",
            "model: missing_",
            r"robot\.yaml:\d+:\d+: missing-file",
        ),
        (
            f"{ROBOT_NAMES[0]}/{DESCRIPTION_FILE}",
            "workspace:",
            "workspac:",
            r"robot\.yaml:\d+:\d+: .*workspac",
        ),
        (
            f"{ROBOT_NAMES[0]}/{DESCRIPTION_FILE}",
            "hand: ../hands/",
            "hand: ../gloves/",
            r"robot\.yaml:\d+:\d+: missing-file",
        ),
    ],
)
def test_a_broken_description_is_a_located_error(
    tmp_path: Path, file: str, old: str, new: str, expected: str
) -> None:
    with pytest.raises(SpecError, match=expected):
        load_robot_file(_broken(tmp_path, file, old, new))


@pytest.mark.parametrize("old", ["body: flange", "excludes: [link_6]"])
def test_a_mount_on_a_body_the_arm_has_not_is_a_robot_model_error(tmp_path: Path, old: str) -> None:
    path = _broken(
        tmp_path,
        f"{ROBOT_NAMES[0]}/{DESCRIPTION_FILE}",
        old,
        old.replace("link_6", "link_9").replace("flange", "flang"),
    )
    with pytest.raises(RobotModelError, match="mount names body"):
        load_scene(robot=load_robot_file(path))


def test_a_description_that_disagrees_with_its_joints_is_refused(tmp_path: Path) -> None:
    name = f"{ROBOT_NAMES[0]}/{DESCRIPTION_FILE}"
    text = (ROBOTS / name).read_text()
    velocity = next(line for line in text.splitlines() if line.strip().startswith("velocity_limits:"))
    path = _broken(tmp_path, name, velocity, velocity.replace("[", "[1.0, "))
    with pytest.raises(SpecError, match="velocity_limits has"):
        load_robot_file(path)
