"""Relations that mean what the guide says, in scenes built to provoke each false alarm (real MuJoCo).

actions/README.md §4: touch, force and position never read A; A means covered, not glimpsed past the arm
or a carried object; contact between two objects is what touches what, whatever a floor's thickness; an
``inside`` relation tells inside from on-the-rim and against-the-wall. §7: a move does not sweep what it
carries through what stands in the way. Each scene here would have raised a false alarm (or a false
success) before these rules, and each test would fail without them.
"""

from __future__ import annotations

import shutil
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from secrun.exceptions import SpecError
from secrun.fsm import Hook
from secrun.paths import ACTIONS
from secrun.runs.action import run_files
from secrun.sim.controller import Controller
from secrun.sim.sensing import Sensing
from secrun.spec import RelationValue, Role, Sensor
from tests.support.scenes import code_scene

N, T, A = RelationValue.N, RelationValue.T, RelationValue.A
R1, R2, R3, R4, R5, R6 = range(6)


def _cube(size: float = 0.04, **pose: Any) -> dict[str, Any]:
    return {
        "name": "cube",
        "shape": "box",
        "size": [size] * 3,
        "pose": pose,
        "mass": 0.1,
        "capabilities": ["graspable"],
    }


def _bin(
    floor: float = 0.004, size: tuple[float, float, float] = (0.12, 0.12, 0.06), **pose: Any
) -> dict[str, Any]:
    return {
        "name": "bin",
        "shape": "open_box",
        "size": list(size),
        "wall": 0.004,
        "floor": floor,
        "pose": pose or {"pos": [0.55, 0.12]},
        "mass": 0.4,
        "capabilities": ["container", "support"],
    }


# --- only vision can fail to see --------------------------------------------------------------------


@pytest.mark.parametrize("sensor", [Sensor.TACTILE, Sensor.FORCE, Sensor.POSITION])
def test_touch_force_and_position_never_read_absent(sensor: Sensor) -> None:
    # The camera looks away, above the table: it sees neither object.
    camera = {"pos": [0.5, 0.0, 1.0], "lookat": [0.5, 0.6, 1.0], "fovy": 40}
    built = code_scene({"obj1": _cube(pos=[0.5, 0.0])}, camera=camera)
    sensing = Sensing(built, sensors=(sensor,) + (Sensor.VISION,) * 5)
    values = sensing.sense()
    assert values[R5] is A, "vision: the cube is out of the camera's view"
    assert values[R1] is N, f"{sensor.value}: the hand does not touch the cube, seen or not"


# --- absent means covered -------------------------------------------------------------------------------


class _LookedPast(Hook):
    """Counts ray checks in which the carried object stopped rays short of an object it does not cover."""

    def __init__(self) -> None:
        self.checks = 0

    def on_start(self, execution) -> None:  # noqa: ANN001
        self.execution = execution

    def after_tick(self) -> None:
        world = getattr(self.execution.world, "inner", self.execution.world)
        self.checks += world.sensing.visibility.looked_past > 0


def test_a_cup_carried_across_the_cameras_view_of_the_bucket_does_not_hide_it(tmp_path: Path) -> None:
    """put_on with the camera low behind the cup's start, looking at the bucket: the carried cup passes right
    through its line of sight. R6 (bucket on table) is constant: a false A would fail the run."""
    scene = (ACTIONS / "scenes" / "put_on.yaml").read_text()
    scene += "camera: {pos: [0.54, -0.55, 0.16], lookat: [0.55, 0.12, 0.035], fovy: 40}\n"
    (tmp_path / "scenes").mkdir()
    (tmp_path / "scenes" / "put_on.yaml").write_text(scene)
    shutil.copy(ACTIONS / "put_on.yaml", tmp_path / "put_on.yaml")
    looked = _LookedPast()
    result = run_files(tmp_path / "put_on.yaml", hooks=[looked])
    assert looked.checks > 0, "the scene does not put the cup in the camera's line of sight to the bucket"
    assert result.outcome.success, result.outcome.failure


def test_a_cover_lowered_over_an_object_still_hides_it() -> None:
    events: list = []
    result = run_files(ACTIONS / "hide.yaml", listener=events.append)
    assert result.outcome.success
    # S3 -> S4: the cover, still in the hand (R1 T), makes the block absent (R4, R6 A).
    into_s4 = next(e for e in events if e.kind.value == "transition" and e.data["to"] == "S4")
    assert into_s4.relations[R1] is T and into_s4.relations[R4] is A and into_s4.relations[R6] is A


# --- contact is what touches what --------------------------------------------------------------------


@pytest.mark.parametrize("floor", [0.002, 0.004, 0.01])
def test_a_cube_on_a_thin_floor_touches_the_container_not_the_table(floor: float) -> None:
    built = code_scene({"obj1": _cube(pos=[0.0, 0.0], rests_on="obj2"), "obj2": _bin(floor=floor)})
    sensing = Sensing(built, sensors=(Sensor.VISION,) * 6)
    values = sensing.sense()
    gap = built.objects[Role.OBJ1].bottom_z(built.data)
    assert gap == pytest.approx(floor, abs=0.001), "the cube stands on the floor"
    assert values[R4] is T, "the cube touches the bin"
    assert values[R5] is N, f"{floor * 1e3:.0f} mm of floor lies between the cube and the table"
    assert values[R6] is T


def test_two_boxes_side_by_side_on_the_table_within_the_margin_touch() -> None:
    built = code_scene({"obj1": _cube(pos=[0.5, 0.0]), "obj2": {**_cube(pos=[0.5, 0.042]), "name": "other"}})
    assert Sensing(built, sensors=(Sensor.VISION,) * 6).sense()[R4] is T, "2 mm apart, nothing between"


def test_a_cube_dropped_into_a_box_never_touches_the_table_through_its_floor() -> None:
    built = code_scene({"obj1": _cube(pos=[0.0, 0.0], rests_on="obj2"), "obj2": _bin(floor=0.01)})
    sensing = Sensing(built, sensors=(Sensor.VISION,) * 6)
    cube = built.objects[Role.OBJ1]
    qpos = built.model.jnt_qposadr[built.model.body_jntadr[cube.body]]
    built.data.qpos[qpos + 2] += 0.10  # held 10 cm up, then let fall onto the 1 cm floor
    controller = Controller(built.robot, built.data)
    readings = []
    for _ in range(50):
        controller.tick()
        readings.append(sensing.sense())
    assert any(r[R4] is T for r in readings), "it landed in the bin"
    assert all(r[R5] is N for r in readings), "the bounce never read the table through the floor"


# --- inside, on the rim, against the wall -------------------------------------------------------------


def _r4(built) -> RelationValue:  # noqa: ANN001
    """R4 as the scene's action reads it: put_in's is vision, inside; with no action, vision, touching."""
    return Sensing(built).sense()[R4]


def test_inside_reads_T_only_down_in_the_box() -> None:
    inside = code_scene({"obj1": _cube(pos=[0.0, 0.0], rests_on="obj2"), "obj2": _bin()}, action="put_in")
    assert _r4(inside) is T
    # Too wide for the 11.2 cm opening: it rests on the rim, seen from a camera low at the side.
    side = {"pos": [0.55, -0.5, 0.03], "lookat": [0.55, 0.12, 0.03], "fovy": 40}
    rim = {"obj1": _cube(size=0.125, pos=[0.0, 0.0], rests_on="obj2"), "obj2": _bin()}
    plain = code_scene(rim, camera=side)
    cube, box = plain.objects[Role.OBJ1], plain.objects[Role.OBJ2]
    assert cube.bottom_z(plain.data) == pytest.approx(box.top_z(plain.data), abs=0.002), "rests_on: the rim"
    assert _r4(plain) is T, "touching the bin, plainly"
    assert _r4(code_scene(rim, action="put_in", camera=side)) is N, "on the rim is not inside"
    # Against the outer wall, on the table.
    against = {"obj1": _cube(pos=[0.55, 0.12 - 0.06 - 0.021]), "obj2": _bin()}
    assert _r4(code_scene(against)) is T
    assert _r4(code_scene(against, action="put_in")) is N, "against the outer wall is not inside"


def test_put_in_succeeds_and_a_cube_too_wide_for_the_opening_fails_with_the_right_diagnosis(
    tmp_path: Path,
) -> None:
    assert run_files(ACTIONS / "put_in.yaml").outcome.success
    scene = (ACTIONS / "scenes" / "put_in.yaml").read_text()
    # A bin whose opening (4.6 cm) is narrower than the 5 cm cube: put down, the cube sits on the rim.
    scene = scene.replace("size: [0.04, 0.04, 0.04]", "size: [0.05, 0.05, 0.05]").replace(
        "size: [0.12, 0.12, 0.06]", "size: [0.054, 0.054, 0.06]"
    )
    (tmp_path / "scenes").mkdir()
    (tmp_path / "scenes" / "put_in.yaml").write_text(scene)
    shutil.copy(ACTIONS / "put_in.yaml", tmp_path / "put_in.yaml")
    # Set on the floor it would stand in the walls: refused before the run, naming why.
    with pytest.raises(SpecError, match=r"inside-solid: .*does not fit the opening of bin \(obj2\)"):
        run_files(tmp_path / "put_in.yaml", retry=0)


# --- moves do not sweep through what stands in the way ------------------------------------------------


class _Closest(Hook):
    """The closest the held cup came to the bucket's side while S3 carried it (before its final descent)."""

    def __init__(self) -> None:
        self.closest = np.inf

    def on_start(self, execution) -> None:  # noqa: ANN001
        self.execution = execution

    def after_tick(self) -> None:
        world = getattr(self.execution.world, "inner", self.execution.world)
        if self.execution.state != 2 or world.progress.index != 0:  # S3's first move: the transit
            return
        data, model = world.data, world.model
        cup, bucket = world.built.objects[Role.OBJ1], world.built.objects[Role.OBJ2]
        lo_c, hi_c = cup.box(model, data)
        lo_b, hi_b = bucket.box(model, data)
        gap = np.maximum(lo_b - hi_c, lo_c - hi_b)
        self.closest = min(self.closest, float(np.linalg.norm(np.maximum(gap, 0.0))))


@pytest.mark.parametrize("transit", ["clear", "direct"])
def test_a_carry_from_a_cut_short_lift_clears_a_tall_bucket(transit: str, tmp_path: Path) -> None:
    """put_on with a 15 cm bucket 16 cm from the cup: the lift ends 1 cm up (S2 -> S3 cuts it short), and
    the straight line from there to above the bucket passes through the bucket's side."""
    action = (
        (ACTIONS / "put_on.yaml")
        .read_text()
        .replace(
            "  S3: [{move: above_obj2}, {move: onto_obj2}]",
            f"  S3: [{{move: {{to: above_obj2, transit: {transit}}}}}, {{move: onto_obj2}}]",
        )
    )
    scene = (
        (ACTIONS / "scenes" / "put_on.yaml").read_text().replace("size: [0.10, 0.07]", "size: [0.10, 0.15]")
    )
    scene = scene.replace("pose: {pos: [0.55, 0.12]}", "pose: {pos: [0.55, 0.04]}")
    (tmp_path / "scenes").mkdir()
    (tmp_path / "put_on.yaml").write_text(action)
    (tmp_path / "scenes" / "put_on.yaml").write_text(scene)
    closest = _Closest()
    result = run_files(tmp_path / "put_on.yaml", hooks=[closest], retry=0)
    if transit == "clear":
        assert result.outcome.success, result.outcome.failure
        assert closest.closest > 0.02, f"the cup came within {closest.closest * 1e3:.0f} mm of the bucket"
    else:
        assert closest.closest < 0.005, "the straight line sweeps the cup into the bucket"


TAKE_OUT = """
name: take_out
description: Lift obj1 out of the open box obj2 and put it down on the place at the goal.
roles: {tool: hand, obj1: graspable, obj2: container, place: surface}
relations:
  tool-obj1:  [variable,  tactile]
  tool-obj2:  [dont_care, vision]
  tool-place: [dont_care, force]
  obj1-obj2:  [variable,  vision, inside]
  obj1-place: [variable,  vision]
  obj2-place: [constant,  vision]
sec:
  tool-obj1:  N T T T N
  tool-obj2:  N N N N N
  tool-place: N N N N N
  obj1-obj2:  T T N N N
  obj1-place: N N N T T
  obj2-place: T T T T T
positions:
  above_obj1: {over: obj1, height: 0.10}
  grasp_obj1: {at: obj1}
  lifted:     {at: obj1, height: 0.15}
  above_goal: {onto: goal, height: 0.05}
  onto_goal:  {onto: goal}
states:
  S1: [{open: {width: 0.07}}, {move: above_obj1}, {move: grasp_obj1}, grasp]
  S2: [{move: lifted}]
  S3: [{move: above_goal}, {move: onto_goal}]
  S4: [ungrasp, {move: lifted}, {move: home}]
"""

TRAY = """
action: take_out
objects:
  tool:  {name: hand, shape: hand}
  obj1: {name: cube, shape: box, size: [0.04, 0.04, 0.04], pose: {rests_on: obj2}, mass: 0.1,
         capabilities: [graspable]}
  obj2: {name: tray, shape: open_box, size: [0.14, 0.14, 0.05], wall: 0.005, floor: 0.004,
         pose: {pos: [0.5, 0.1]}, mass: 0.5, capabilities: [container, support]}
  place: {name: table, shape: table}
goal: [0.5, -0.15]
randomize:
  obj2: {x: [-0.03, 0.03], y: [-0.03, 0.03], yaw: [-20, 20]}
  obj1: {x: [-0.02, 0.02], y: [-0.02, 0.02], yaw: [-30, 30]}
"""


@pytest.mark.parametrize("seed", [None, 1, 2, 3])
def test_a_cube_taken_out_of_a_box_rises_out_of_it_before_it_goes_across(
    seed: int | None, tmp_path: Path
) -> None:
    """R4 (inside) turns N as the cube leaves the floor, and the lift is cut short there, deep in the tray:
    the carry to the goal must rise out of the tray first, or the cube hits its wall (R4 T again)."""
    (tmp_path / "scenes").mkdir()
    (tmp_path / "take_out.yaml").write_text(TAKE_OUT)
    (tmp_path / "scenes" / "take_out.yaml").write_text(TRAY)
    result = run_files(tmp_path / "take_out.yaml", seed=seed, retry=0)
    assert result.outcome.success, result.outcome.failure
