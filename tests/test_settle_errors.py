"""A scene that does not settle is a located error with a code, at the scene file's entry of the object at
fault: MuJoCo's warnings, a held tool the pads do not grip, an object that never comes to rest.

The object that never rests is a fixture (tests/data/invalid_scenes/error_unstable_object.yaml, checked by
tests/test_scenes.py with the others); MuJoCo warnings are set here on the built scene, since a scene file
that reliably makes MuJoCo warn is a scene MuJoCo would have to mis-simulate.
"""

from __future__ import annotations

from pathlib import Path

import mujoco
import pytest

from secrun.cli import main
from secrun.exceptions import SpecError
from secrun.paths import ACTIONS, SCENES
from secrun.sim.scene import BuiltScene, build_scene, scene_action, settle
from secrun.spec import Role, Thresholds, load_action, load_file, load_scene_file

UNSTABLE = Path(__file__).parent / "data" / "invalid_scenes" / "error_unstable_object.yaml"


def _built(stem: str) -> BuiltScene:
    scene = load_scene_file(SCENES / f"{stem}.yaml")
    return build_scene(scene, scene_action(scene))


def _line_col(stem: str, *path: str) -> tuple[int, int]:
    mark = load_file(SCENES / f"{stem}.yaml").locate(path)
    return mark.line, mark.col


def _warn(built: BuiltScene, warning: mujoco.mjtWarning, info: int) -> None:
    stat = built.data.warning[warning]
    stat.number, stat.lastinfo = 1, info


def test_a_mujoco_warning_is_located_at_the_object_whose_joint_it_names() -> None:
    built = _built("put_on")
    cup = built.objects[Role.OBJ1]
    _warn(built, mujoco.mjtWarning.mjWARN_BADQACC, int(built.model.body_dofadr[cup.body]))
    with pytest.raises(SpecError) as caught:
        settle(built)
    err = caught.value
    assert err.code == "mujoco-warning" and (err.line, err.col) == _line_col("put_on", "objects", "obj1")
    assert "mjWARN_BADQACC" in err.message and cup.name in err.message


def test_a_mujoco_warning_of_no_object_is_located_at_the_objects_key() -> None:
    built = _built("put_on")
    _warn(built, mujoco.mjtWarning.mjWARN_CONTACTFULL, 0)
    with pytest.raises(SpecError) as caught:
        settle(built)
    err = caught.value
    mark = load_file(SCENES / "put_on.yaml").locate(("objects",), key=True)
    assert (err.code, err.line, err.col) == ("mujoco-warning", mark.line, mark.col)
    assert "mjWARN_CONTACTFULL" in err.message


def test_a_held_tool_the_pads_do_not_grip_is_located_at_the_tool() -> None:
    scene = load_scene_file(SCENES / "stir.yaml")
    # The pads squeeze the spoon with a few newtons; asking for 50 N of touch, they do not grip it.
    action = load_action(ACTIONS / "stir.yaml").model_copy(
        update={"thresholds": Thresholds(touch_force=50.0)}
    )
    built = build_scene(scene, action)
    with pytest.raises(SpecError) as caught:
        settle(built)
    err = caught.value
    assert err.code == "loose-grip" and (err.line, err.col) == _line_col("stir", "objects", "tool")
    assert "the pads do not grip the held" in err.message


def test_an_object_that_never_rests_stops_the_run_with_one_located_line(
    capsys: pytest.CaptureFixture[str],
) -> None:
    assert main([str(ACTIONS / "put_on.yaml"), "--scene", str(UNSTABLE)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1, err
    assert err[0].startswith(f"secrun: {UNSTABLE}:6:10: unstable-object: objects.obj1: ball still moves at ")
