"""A scene that cannot be built, does not settle or blows up mid-run is a located error with a code, at the
scene file's entry of the object at fault: what MuJoCo or arithmetic refuses, MuJoCo's warnings (while
settling and during the run), a held tool the pads do not grip, an object that never comes to rest.

The object that never rests is a fixture (tests/data/invalid_scenes/error_unstable_object.yaml, checked by
tests/sim/test_scenes.py with the others); MuJoCo warnings are set here on the built scene, since a scene file
that reliably makes MuJoCo warn is a scene MuJoCo would have to mis-simulate.
"""

from __future__ import annotations

from pathlib import Path

import mujoco
import pytest

from secrun.cli import main
from secrun.exceptions import SpecError
from secrun.fsm import Hook
from secrun.paths import ACTIONS, SCENES
from secrun.runs.action import run_files
from secrun.sim.scene import BuiltScene, build_scene, scene_action, settle
from secrun.spec import Role, Thresholds, load_action, load_file, load_scene_file
from tests.support.data import INVALID_SCENES

UNSTABLE = INVALID_SCENES / "error_unstable_object.yaml"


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


# --- building: what passes the model's checks but MuJoCo or arithmetic refuses -------------------------


def _past_the_checks(stem: str, role: Role, **values: object):  # noqa: ANN202
    """The default scene of ``stem`` with values set on one object after validation (no file can hold
    them: the model's bounds refuse them), as a scene built in code might."""
    scene = load_scene_file(SCENES / f"{stem}.yaml")
    obj = scene.objects.of(role)
    for key, value in values.items():
        object.__setattr__(obj, key, value)
    return scene


def test_arithmetic_that_fails_on_an_objects_numbers_is_blamed_on_the_object() -> None:
    scene = _past_the_checks("stir", Role.OBJ1, fill=0.0)  # a liquid of no height: no volume for its mass
    with pytest.raises(SpecError) as caught:
        build_scene(scene, scene_action(scene))
    err = caught.value
    assert err.code == "cannot-build" and (err.line, err.col) == _line_col("stir", "objects", "obj1")
    assert "soup (obj1)" in err.message and "divide by zero" in err.message


def test_a_value_mujoco_refuses_is_blamed_on_the_object_it_names() -> None:
    scene = _past_the_checks("put_on", Role.OBJ2, mass=-1.0)  # MuJoCo: "mass ... negative in geom 'bucket'"
    with pytest.raises(SpecError) as caught:
        build_scene(scene, scene_action(scene))
    err = caught.value
    assert err.code == "cannot-build" and (err.line, err.col) == _line_col("put_on", "objects", "obj2")
    assert err.message.startswith(
        "objects.obj2: MuJoCo refuses bucket (obj2): Error: mass, inertia or density"
    )


def test_mujoco_warnings_are_counted_not_printed_nor_logged_to_a_file(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capfd: pytest.CaptureFixture[str]
) -> None:
    """MuJoCo's own channel prints each warning and appends it to MUJOCO_LOG.TXT in the working directory;
    with secrun.sim imported, only MjData.warning counts it (what settle reads)."""
    import secrun.sim  # noqa: F401  (the import installs the callback)

    monkeypatch.chdir(tmp_path)
    model = mujoco.MjModel.from_xml_string(
        '<mujoco><worldbody><body><freejoint/><geom size="0.1"/></body></worldbody></mujoco>'
    )
    data = mujoco.MjData(model)
    data.qvel[:] = 1e300  # blows up at the first step
    mujoco.mj_step(model, data)
    assert data.warning[mujoco.mjtWarning.mjWARN_BADQVEL].number == 1
    out, err = capfd.readouterr()
    assert (out, err) == ("", "")
    assert not (tmp_path / "MUJOCO_LOG.TXT").exists()


class _BlowUp(Hook):
    """At the second state, gives the bucket an impossible speed: MuJoCo warns and resets the state."""

    def on_start(self, execution) -> None:  # noqa: ANN001
        self.execution = execution

    def before_tick(self) -> None:
        if self.execution.state == 1:
            world = self.execution.world
            bucket = world.built.objects[Role.OBJ2]
            world.data.qvel[world.model.body_dofadr[bucket.body]] = 1e300


def test_a_simulation_that_blows_up_mid_run_stops_it_at_the_object_at_fault() -> None:
    with pytest.raises(SpecError) as caught:
        run_files(ACTIONS / "put_on.yaml", hooks=[_BlowUp()])
    err = caught.value
    assert err.code == "mujoco-warning" and (err.line, err.col) == _line_col("put_on", "objects", "obj2")
    assert "MuJoCo warned at " in err.message and "s of the run (mjWARN_BADQVEL), at bucket" in err.message
