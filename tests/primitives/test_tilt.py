"""``tilt``: parsed and validated as the other primitives are; on every robot a held cup turns by its angle.

No mocks: the cup is held by the pads' friction alone in the put_on scene, and its orientation is measured
on the free body MuJoCo integrates.
"""

from __future__ import annotations

import re
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from secrun.exceptions import PrimitiveError, SpecError
from secrun.paths import ACTIONS, SCENES
from secrun.primitives.tilt import Tilt, TiltPrimitive
from secrun.sim.primitives import PrimitiveContext, build, held_object, run_primitives
from secrun.sim.primitives.cartesian import rotation_vector
from secrun.sim.scene import build_scene, settle
from secrun.spec import Role, lint_file, load_action, load_scene_file
from secrun.spec.robot import robot_names

#: put_on with a pour in its carrying state: the cup lifted, tipped toward the bucket and back.
POUR_STATE = "  S2: [{move: lifted}, {tilt: {angle: 90, toward: obj2}}, {tilt: {angle: -90, toward: obj2}}]\n"
#: The measured turn of the cup may differ from the commanded one by this [deg] (soft pads, a held cup).
TOLERANCE = 5.0


def action_with(tmp_path: Path, state: str) -> Path:
    """put_on.yaml with its S2 outputs replaced by ``state`` (a whole line), written as ``put_on.yaml``."""
    text = (ACTIONS / "put_on.yaml").read_text()
    lines = [state if line.startswith("  S2:") else line for line in text.splitlines(keepends=True)]
    path = tmp_path / "put_on.yaml"
    path.write_text("".join(lines))
    return path


# --- the file model ----------------------------------------------------------------------------------


def test_a_tilt_is_read_with_its_defaults_and_label(tmp_path: Path) -> None:
    action = load_action(action_with(tmp_path, POUR_STATE))
    lift, tip, back = action.outputs(2)
    assert isinstance(tip, Tilt) and isinstance(back, Tilt)
    assert (tip.angle, tip.toward.value if tip.toward else None, tip.axis, tip.speed) == (
        90,
        "obj2",
        None,
        45,
    )
    assert tip.label == "tilt(90 deg toward obj2)"
    assert Tilt(angle=-30, axis="y").label == "tilt(-30 deg about y)"


def test_an_action_that_pours_lints_clean(tmp_path: Path) -> None:
    assert lint_file(action_with(tmp_path, POUR_STATE)) == []


BAD = [
    ("{tilt: {angle: 200, toward: obj2}}", "out-of-range", "200 is out of range"),
    ("{tilt: {angle: 90, axis: z}}", "bad-value", "'z' is not one of"),
    ("{tilt: {angle: 90}}", "bad-value", "exactly one of 'toward'"),
    ("{tilt: {angle: 90, toward: obj2, axis: x}}", "bad-value", "got both"),
    ("{tilt: {angle: 0, axis: x}}", "bad-value", "turns nothing"),
    ("{tilt: {angle: 45, toward: tool}}", "bad-value", "not toward the tool"),
    ("{tilt: {angle: 45, axis: x, speed: 0}}", "out-of-range", "out of range"),
    ("{tilt: {axis: x}}", "missing-key", "'angle' is missing"),
    ("{tilt: {angle: 45, axis: x, pour: yes}}", "unknown-key", "pour"),
    ("tilt", "unknown-primitive", "valid: close, exert, grasp, move, open, tilt, ungrasp"),
]


@pytest.mark.parametrize(("item", "code", "fragment"), BAD, ids=[b[0] for b in BAD])
def test_a_bad_tilt_is_a_located_error(tmp_path: Path, item: str, code: str, fragment: str) -> None:
    path = action_with(tmp_path, f"  S2: [{{move: lifted}}, {item}]\n")
    with pytest.raises(SpecError, match=re.escape(fragment)) as info:
        load_action(path)
    line = next(i for i, text in enumerate(path.read_text().splitlines(), 1) if text.startswith("  S2:"))
    assert (info.value.code, info.value.line) == (code, line), str(info.value)


def test_a_tilt_toward_a_role_the_action_leaves_unused_is_a_lint_error(tmp_path: Path) -> None:
    """pick_place has no obj2: tipping toward it is found by lint, at the item, before any scene."""
    text = (ACTIONS / "pick_place.yaml").read_text()
    assert "obj2: unused" in text
    carrying = next(line for line in text.splitlines(keepends=True) if line.startswith("  S2:"))
    pour = carrying.rstrip().removesuffix("]") + ", {tilt: {angle: 60, toward: obj2}}]\n"
    path = tmp_path / "pick_place.yaml"
    path.write_text(text.replace(carrying, pour, 1))
    line = next(i for i, text in enumerate(path.read_text().splitlines(), 1) if text.startswith("  S2:"))
    found = [(e.code, e.line, e.message) for e in lint_file(path)]
    message = "states.S2[1]: tilt(60 deg toward obj2) is relative to obj2, which is unused"
    assert ("unused-role", line, message) in found, found
    about_an_axis = pour.replace("toward: obj2", "axis: x")
    path.write_text(text.replace(carrying, about_an_axis, 1))
    assert [e.code for e in lint_file(path)] == []


def test_a_bad_tilt_exits_2_with_one_located_line(tmp_path: Path) -> None:
    path = action_with(tmp_path, "  S2: [{move: lifted}, {tilt: {angle: 270, toward: obj2}}]\n")
    result = subprocess.run(
        [sys.executable, "-m", "secrun.cli", str(path)],
        capture_output=True,
        text=True,
        timeout=120,
        check=False,
    )
    assert result.returncode == 2, result.stdout + result.stderr
    (line,) = result.stderr.strip().splitlines()
    # Located at the angle's value: `  S2: [{move: lifted}, {tilt: {angle: ` is 38 characters.
    assert line == (
        f"secrun: {path}:30:39: out-of-range: "
        "states.S2[1].tilt.angle: 270 is out of range: allowed -180 to 180"
    )
    assert "Traceback" not in result.stderr


# --- on every robot ----------------------------------------------------------------------------------


def held_cup(robot: str) -> PrimitiveContext:
    """The put_on scene on ``robot``, settled, with the cup grasped and lifted (put_on's S1 and S2)."""
    action = load_action(ACTIONS / "put_on.yaml")
    built = build_scene(load_scene_file(SCENES / "put_on.yaml").run_by(robot), action)
    controller = settle(built)
    ctx = PrimitiveContext.for_scene(built, controller, action)
    run_primitives([build(p, ctx) for p in (*action.outputs(1), *action.outputs(2))], controller, 30.0)
    assert held_object(ctx) is ctx.objects[Role.OBJ1], "the cup is held before it is tilted"
    return ctx


def tilt(ctx: PrimitiveContext, spec: Tilt) -> tuple[TiltPrimitive, float]:
    """Runs ``spec``; the primitive and how far the cup turned [deg] (measured on its body)."""
    cup = ctx.objects[Role.OBJ1]
    before = cup.rotation(ctx.data).copy()
    prim = build(spec, ctx)
    assert isinstance(prim, TiltPrimitive)
    run_primitives([prim], ctx.controller, 20.0)
    turned = np.degrees(np.linalg.norm(rotation_vector(cup.rotation(ctx.data) @ before.T)))
    return prim, float(turned)


@pytest.mark.parametrize("robot", robot_names())
def test_a_held_cup_is_poured_toward_the_bucket_and_set_upright_again(robot: str) -> None:
    ctx = held_cup(robot)
    cup, bucket = ctx.objects[Role.OBJ1], ctx.objects[Role.OBJ2]
    upright = cup.rotation(ctx.data).copy()
    centre = cup.position(ctx.data).copy()

    prim, turned = tilt(ctx, Tilt(angle=90, toward="obj2"))
    assert prim.shortfall == ""
    assert turned == pytest.approx(90.0, abs=TOLERANCE)
    assert held_object(ctx) is cup, "still held, tipped over"
    # Its top now points at the bucket (horizontally), and it turned where it was, about its centre.
    top = cup.rotation(ctx.data)[:, 2]
    toward = bucket.position(ctx.data)[:2] - centre[:2]
    assert np.degrees(np.arccos(top[:2] @ toward / np.linalg.norm(toward))) < TOLERANCE
    assert abs(top[2]) < np.sin(np.radians(TOLERANCE))
    assert np.linalg.norm(cup.position(ctx.data) - centre) < 0.02

    prim, turned = tilt(ctx, Tilt(angle=-90, toward="obj2"))
    assert prim.shortfall == ""
    assert turned == pytest.approx(90.0, abs=TOLERANCE)
    back = np.degrees(np.linalg.norm(rotation_vector(cup.rotation(ctx.data) @ upright.T)))
    assert back < TOLERANCE, "upright again"
    assert held_object(ctx) is cup


@pytest.mark.parametrize("robot", robot_names())
def test_a_tilt_about_a_world_axis_turns_the_cup_right_handed(robot: str) -> None:
    ctx = held_cup(robot)
    prim, turned = tilt(ctx, Tilt(angle=-60, axis="x"))
    assert prim.shortfall == ""
    assert turned == pytest.approx(60.0, abs=TOLERANCE)
    top = ctx.objects[Role.OBJ1].rotation(ctx.data)[:, 2]
    # -60 deg about +x takes +z toward +y: (0, sin 60, cos 60).
    assert top == pytest.approx([0.0, np.sin(np.radians(60)), np.cos(np.radians(60))], abs=0.09)


def test_a_tilt_toward_what_the_scene_does_not_have_fails_before_motion() -> None:
    ctx = held_cup("kuka_lwr4")
    assert ctx.goal is None, "put_on's scene has no goal point"
    q = ctx.controller.q_ref.copy()
    with pytest.raises(PrimitiveError, match="toward goal: the scene defines no goal point"):
        build(Tilt(angle=45, toward="goal"), ctx).start()
    with pytest.raises(PrimitiveError, match="toward obj1: that is the object the hand holds"):
        build(Tilt(angle=45, toward="obj1"), ctx).start()
    assert ctx.controller.q_ref == pytest.approx(q), "nothing moved"
