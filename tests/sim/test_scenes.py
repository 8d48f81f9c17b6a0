"""Every scene file on disk loads, validates, builds, rests and starts its action; every bad one is located.

Parametrised over ``actions/scenes/*.yaml`` and ``tests/data/invalid_scenes/*.yaml``: adding a file adds its
tests. A bad fixture opens with ``# expect: CODE LINE:COL MESSAGE-FRAGMENT`` and ``# fault: what is wrong``.
"""

from __future__ import annotations

import json
import re
from pathlib import Path

import jsonschema
import mujoco
import numpy as np
import pytest
import yaml

from secrun.exceptions import SecrunError, SpecError
from secrun.paths import ACTIONS, SCENES, SCHEMAS
from secrun.sim.precondition import check_first_column
from secrun.sim.scene import BuiltScene, build_scene, scene_action, settle
from secrun.sim.sensing import Sensing
from secrun.spec import RelationValue, Role, load_scene_file, schema
from tests.support.data import INVALID_SCENES

SCENE_FILES = sorted(SCENES.glob("*.yaml"))
ACTION_FILES = sorted(ACTIONS.glob("*.yaml"))
INVALID = INVALID_SCENES
FIXTURES = sorted(INVALID.glob("*.yaml"))
SEEDS = range(5)
_EXPECT = re.compile(r"^# expect: (?P<code>[a-z-]+) (?P<line>\d+):(?P<col>\d+) (?P<fragment>.+)$")


def _ids(paths: list[Path]) -> list[str]:
    return [p.stem for p in paths]


def _build(path: Path, seed: int | None = None) -> BuiltScene:
    scene = load_scene_file(path)
    rng = None if seed is None else np.random.default_rng(seed)
    return build_scene(scene, scene_action(scene), rng)


def _movable(built: BuiltScene) -> dict[Role, int]:
    """Role → body of every object that can move on its own (not the hand, the table, content)."""
    return {
        role: obj.body for role, obj in built.objects.items() if obj.kind not in ("hand", "table", "content")
    }


def test_every_action_has_a_default_scene() -> None:
    missing = [p.stem for p in ACTION_FILES if not (SCENES / p.name).is_file()]
    assert not missing, f"actions without actions/scenes/<stem>.yaml: {missing}"


def test_scene_schema_is_fresh() -> None:
    assert "scene.schema.json" in schema.SCHEMAS
    assert "scene.schema.json" not in schema.stale(SCHEMAS), "run `python -m secrun.spec`"


@pytest.mark.parametrize("path", SCENE_FILES, ids=_ids(SCENE_FILES))
def test_scene_file_header_and_schema(path: Path) -> None:
    first = path.read_text().splitlines()[:2]
    assert first[0] == "# yaml-language-server: $schema=../../schemas/scene.schema.json"
    assert first[1].startswith("# ") and len(first[1]) > 10, "the second line says what the scene shows"
    validator = jsonschema.Draft202012Validator(json.loads((SCHEMAS / "scene.schema.json").read_text()))
    errors = [e.message for e in validator.iter_errors(yaml.safe_load(path.read_text()))]
    assert not errors


@pytest.mark.parametrize("path", SCENE_FILES, ids=_ids(SCENE_FILES))
def test_scene_serves_the_action_of_its_stem(path: Path) -> None:
    scene = load_scene_file(path)
    assert scene.action == path.stem
    assert scene_action(scene).name == path.stem


@pytest.mark.parametrize("path", SCENE_FILES, ids=_ids(SCENE_FILES))
def test_scene_objects_are_within_reach_and_graspable(path: Path) -> None:
    built = _build(path)
    for role, obj in built.objects.items():
        if obj.kind in ("hand", "table", "content") or obj.held:
            continue
        x, y, _ = obj.position(built.data)
        assert 0.4 <= x <= 0.65 and abs(y) <= 0.25, f"{obj.name} ({role.value}) at ({x:.3f}, {y:.3f})"
        if "graspable" in [c.value for c in obj.capabilities] and obj.kind != "cover":
            width = 2 * min(obj.half_size[:2])
            assert 0.04 <= width <= 0.06, f"{obj.name} is {width:.3f} m wide; the gripper stroke is 0.10 m"


@pytest.mark.parametrize("path", SCENE_FILES, ids=_ids(SCENE_FILES))
def test_scene_rests_for_1s_holding_home_and_starts_its_action(path: Path) -> None:
    built = _build(path)
    start = {role: built.data.xpos[body].copy() for role, body in _movable(built).items()}
    settle(built, duration=1.0)
    model, data = built.model, built.data
    assert [w.number for w in data.warning] == [0] * len(data.warning)
    for role, body in _movable(built).items():
        moved = np.linalg.norm(data.xpos[body] - start[role])
        vel = np.zeros(6)
        mujoco.mj_objectVelocity(model, data, mujoco.mjtObj.mjOBJ_BODY, body, vel, 0)
        assert moved < 0.002, f"{built.objects[role].name} moved {moved * 1e3:.1f} mm while settling"
        assert np.linalg.norm(vel[3:]) < 1e-3, f"{built.objects[role].name} still moves"
    assert np.abs(built.robot.q(data) - built.robot.home).max() < 2e-3
    sensed = Sensing(built).sense()
    assert built.action is not None
    assert sensed == built.action.sec.columns()[0]


@pytest.mark.parametrize("seed", SEEDS)
@pytest.mark.parametrize("path", SCENE_FILES, ids=_ids(SCENE_FILES))
def test_randomised_scene_builds_and_starts_its_action(path: Path, seed: int) -> None:
    built = _build(path, seed)
    nominal = _build(path)
    varied = load_scene_file(path).randomize
    if any(varied.of(r.value) is not None for r in Role):
        assert built.placements != nominal.placements, "the seed changed nothing"
    settle(built)
    check_first_column(built)


@pytest.mark.parametrize("path", SCENE_FILES[:1], ids=_ids(SCENE_FILES[:1]))
def test_same_seed_same_scene(path: Path) -> None:
    a, b = _build(path, 7), _build(path, 7)
    assert a.placements == b.placements
    np.testing.assert_array_equal(a.data.qpos, b.data.qpos)


def test_held_tool_is_gripped_by_friction_not_welded() -> None:
    built = _build(SCENES / "stir.yaml")
    active = [built.model.equality(i).name for i in range(built.model.neq) if built.data.eq_active[i]]
    assert active == ["finger_coupling"], "only the finger coupling: no weld holds the spoon"
    settle(built)
    left, right = built.robot.touch(built.data)
    assert left > 5.0 and right > 5.0
    tool = built.objects[Role.TOOL]
    tcp, _ = built.robot.tcp_pose(built.data)
    assert abs(tool.position(built.data)[2] - tcp[2]) < tool.half_size[2]
    # Open the hand: the spoon must fall, so only the pads held it.
    controller = settle(built, duration=0.0)
    controller.set_gripper(0.09)
    controller.run(0.5)
    assert tool.position(built.data)[2] < tcp[2] - 0.1


@pytest.mark.parametrize("path", FIXTURES, ids=_ids(FIXTURES))
def test_bad_scene_gives_its_located_error(path: Path) -> None:
    match = _EXPECT.match(path.read_text().splitlines()[0])
    assert match, f"{path.name}: first line must be '# expect: CODE LINE:COL MESSAGE-FRAGMENT'"
    assert path.read_text().splitlines()[1].startswith("# fault: ")
    with pytest.raises(SpecError) as caught:
        scene = load_scene_file(path)
        built = build_scene(scene, scene_action(scene))
        settle(built)
        check_first_column(built)
    err = caught.value
    assert (err.code, err.line, err.col) == (match["code"], int(match["line"]), int(match["col"])), str(err)
    assert match["fragment"] in err.message
    assert str(err).startswith(f"{path}:{err.line}:{err.col}: {err.code}: ")


def test_scene_without_source_raises_scene_error() -> None:
    scene = load_scene_file(SCENES / "put_on.yaml")
    from_code = type(scene).model_validate(scene.model_dump(by_alias=True))
    action = scene_action(scene)
    bad = from_code.model_copy(update={"action": "take_down"})
    with pytest.raises(SecrunError, match="serves 'take_down', not 'put_on'"):
        build_scene(bad, action)


def test_unused_roles_read_absent() -> None:
    built = _build(SCENES / "pick_place.yaml")
    settle(built)
    sensed = Sensing(built).sense()
    assert sensed[1] is sensed[3] is sensed[5] is RelationValue.A


def test_robot_base_pose_moves_the_robot_and_its_reach() -> None:
    scene = load_scene_file(SCENES / "put_on.yaml")
    action = scene_action(scene)
    shifted = scene.model_copy(update={"robot": type(scene.robot)(pos=(0.05, 0.0, 0.0), yaw=0.0)})
    built = build_scene(shifted, action)
    tcp, _ = built.robot.tcp_pose(built.data)
    nominal = build_scene(scene, action)
    np.testing.assert_allclose(tcp - nominal.robot.tcp_pose(nominal.data)[0], [0.05, 0.0, 0.0], atol=1e-9)
    settle(built)
    check_first_column(built)
    turned = scene.model_copy(update={"robot": type(scene.robot)(pos=(0.0, 0.0, 0.0), yaw=90.0)})
    with pytest.raises(SecrunError, match="out-of-reach"):
        build_scene(turned, action)


def _build_put_on(**objects: dict) -> BuiltScene:
    """put_on's default scene with some objects' entries changed, written in code (no file: the errors are
    SceneErrors naming the key path), built for put_on."""
    scene = load_scene_file(SCENES / "put_on.yaml")
    data = scene.model_dump(by_alias=True, exclude_none=True)
    for role, update in objects.items():
        data["objects"][role] = {**data["objects"][role], **update}
    return build_scene(type(scene).model_validate(data), scene_action(scene))


def test_every_name_of_the_robot_scene_is_reserved_for_objects() -> None:
    from secrun.exceptions import SceneError
    from secrun.sim.assembly import scene_spec

    spec = scene_spec()
    names = sorted(
        {e.name for kind in ("bodies", "geoms", "sites", "joints") for e in getattr(spec, kind)} - {""}
    )
    assert {"gripper", "base", "link_3", "left_pad", "table", "table_top", "tcp", "joint_a1"} <= set(names)
    for name in names:
        with pytest.raises(
            SceneError, match=r"objects\.obj1\.name: reserved-name: .*call it something else"
        ) as e:
            _build_put_on(obj1={"name": name})
        assert f"{name!r} is already the robot scene's" in str(e.value)
    # The hand and the table are the robot scene's own: their names add nothing to it.
    _build_put_on(place={"name": "table_top"}, tool={"name": "gripper"})


def test_names_an_objects_parts_take_are_taken() -> None:
    from secrun.exceptions import SceneError

    # A container's floor geom is <name>_floor: another object cannot be called that.
    with pytest.raises(
        SceneError,
        match=r"objects\.obj2\.name: duplicate-name: .*'cup_floor' is already the floor geom of cup \(obj1\)"
        r".*e\.g\. 'obj2_cup_floor'",
    ):
        _build_put_on(obj1={"shape": "container"}, obj2={"name": "cup_floor"})
    # An open box's walls are <name>_wall_nx, _px, _ny, _py.
    with pytest.raises(SceneError, match=r"'cup_wall_py' is already the wall geom py of cup \(obj1\)"):
        _build_put_on(obj1={"shape": "open_box", "size": [0.05, 0.05, 0.08]}, obj2={"name": "cup_wall_py"})
    # The builder's own namespace (its contact sensors) and camera.
    for name in ("secrun_contact_tool_obj1", "scene_file_camera"):
        with pytest.raises(SceneError, match="reserved-name"):
            _build_put_on(obj2={"name": name})
    # A free joint is <name>_free; a fixed object has none, so the name is free again.
    with pytest.raises(SceneError, match="'cup_free' is already the free joint of cup"):
        _build_put_on(obj2={"name": "cup_free"})
    _build_put_on(obj1={"fixed": True}, obj2={"name": "cup_free"})
