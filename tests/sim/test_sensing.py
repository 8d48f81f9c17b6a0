"""Sensing in real MuJoCo physics: the arm moves by IK and the joint-impedance controller, objects are held by
friction, and each relation is read from the sensors as the action's ``relations`` say (no scripted values).
"""

from __future__ import annotations

from typing import Any

import mujoco
import numpy as np
import pytest

from secrun.paths import SCENES
from secrun.sim.controller import Controller
from secrun.sim.ik import tcp_down
from secrun.sim.scene import BuiltScene, build_scene, scene_action, settle
from secrun.sim.sensing import Sensing
from secrun.spec import RelationValue, Role, Sensor, load_scene_file
from tests.support.scenes import code_scene

N, T, A = RelationValue.N, RelationValue.T, RelationValue.A
R1, R2, R3, R4, R5, R6 = range(6)


def _scene_built(stem: str) -> tuple[BuiltScene, Controller]:
    scene = load_scene_file(SCENES / f"{stem}.yaml")
    built = build_scene(scene, scene_action(scene))
    return built, settle(built)


def _move_tcp(built: BuiltScene, ctl: Controller, pos: np.ndarray, duration: float = 1.0) -> None:
    """Drive the TCP (pointing down) to ``pos`` along a smooth joint-space path, then hold 0.2 s."""
    q0 = ctl.q_ref.copy()
    q1 = built.ik.solve(np.asarray(pos, dtype=float), tcp_down(), q_init=q0)
    n = max(1, round(duration / ctl.control_period))
    for i in range(1, n + 1):
        ctl.set_reference(q0 + (0.5 - 0.5 * np.cos(np.pi * i / n)) * (q1 - q0))
        ctl.tick()
    ctl.run(0.2)


def _box(name: str, x: float, y: float, size: float = 0.04, **extra: Any) -> dict[str, Any]:
    return {
        "name": name,
        "shape": "box",
        "size": [size] * 3,
        "pose": {"pos": [x, y]},
        "mass": 0.1,
        "capabilities": ["graspable"],
        **extra,
    }


def _grasp(built: BuiltScene, ctl: Controller, role: Role = Role.OBJ1) -> np.ndarray:
    """Top grasp of the role's object, 2.5 cm below its top; returns the grasp TCP position."""
    obj = built.objects[role]
    at = obj.position(built.data)
    at[2] = obj.top_z(built.data) - 0.025
    _move_tcp(built, ctl, at + [0, 0, 0.10])
    _move_tcp(built, ctl, at, duration=0.8)
    return at


def test_hand_grasping_an_object_reads_touch_then_lifting_it_leaves_the_table() -> None:
    built, ctl = _scene_built("put_on")
    sensing = Sensing(built)
    assert sensing.sense()[R1] is N
    at = _grasp(built, ctl)
    assert sensing.sense()[R1] is N, "open pads around the cup do not touch it"
    ctl.set_gripper(0.0)
    ctl.run(0.5)
    assert min(built.robot.touch(built.data)) > built.action.thresholds.touch_force
    sensed = sensing.sense()
    assert sensed[R1] is T and sensed[R5] is T
    _move_tcp(built, ctl, at + [0, 0, 0.08])
    sensed = sensing.sense()
    assert sensed[R1] is T, "still held after the lift"
    assert sensed[R5] is N, "the cup has left the table"
    assert sensed[R6] is T, "the bucket stays on the table"


def test_holding_an_object_never_flickers() -> None:
    built, ctl = _scene_built("put_on")
    at = _grasp(built, ctl)
    ctl.set_gripper(0.0)
    ctl.run(0.3)
    _move_tcp(built, ctl, at + [0, 0, 0.05])
    sensing = Sensing(built, hidden_every=1)
    seen = set()
    for _ in range(round(1.0 / ctl.control_period)):  # 1 s at the control rate, ray casts every tick
        ctl.tick()
        seen.add(sensing.sense())
    assert seen == {(T, N, N, N, N, T)}


def test_scene_at_rest_never_flickers() -> None:
    built, ctl = _scene_built("hide")
    sensing = Sensing(built, hidden_every=1)
    seen = set()
    for _ in range(200):
        ctl.tick()
        seen.add(sensing.sense())
    assert seen == {built.action.sec.columns()[0]}


def test_object_on_a_support_touches_it_not_the_table() -> None:
    built, ctl = _scene_built("take_down")
    sensed = Sensing(built).sense()
    assert (sensed[R4], sensed[R5], sensed[R6]) == (T, N, T)
    at = _grasp(built, ctl)
    ctl.set_gripper(0.0)
    ctl.run(0.5)
    _move_tcp(built, ctl, at + [0, 0, 0.06])
    assert Sensing(built).sense()[R4] is N, "lifted off the bucket"


def test_an_object_under_a_cover_is_absent_and_reappears_when_the_cover_is_lifted() -> None:
    built, ctl = _scene_built("uncover")
    sensing = Sensing(built)
    sensed = sensing.sense()
    assert sensing.hidden[2]
    assert (sensed[R2], sensed[R4], sensed[R6]) == (A, A, A)
    assert sensed[R5] is T, "the cover itself is seen, standing on the table"
    at = _grasp(built, ctl)
    ctl.set_gripper(0.0)
    ctl.run(0.5)
    _move_tcp(built, ctl, at + [0, 0, 0.10])
    sensed = Sensing(built).sense()
    assert (sensed[R4], sensed[R6]) == (N, T), "the block is seen again, on the table, apart from the cover"


def _cover_and_block(cover_at: tuple[float, float]) -> Sensing:
    """A 6.5 cm cover and a 3 cm block at (0.50, 0), which is farther from the camera (at x = 1.6)."""
    cover = {
        "name": "cover",
        "shape": "cover",
        "size": [0.065, 0.06],
        "pose": {"pos": list(cover_at)},
        "mass": 0.1,
    }
    built = code_scene({"obj1": cover, "obj2": _box("block", 0.50, 0.0, 0.03)})
    return Sensing(built)


def test_a_partly_covered_object_is_still_seen() -> None:
    # The cover stands between the camera and the block, a little to the side: some rays to the block are
    # blocked, not all, so the block is seen.
    sensing = _cover_and_block((0.56, 0.04))
    sensed = sensing.sense()
    rays = sensing.ray_blocked[sensing.ray_owner == 2]
    assert 0 < rays.sum() < len(rays), f"blocked rays to the block: {rays.astype(int)}"
    assert not sensing.hidden.any()
    assert sensed[R4] is N and sensed[R6] is T


def test_an_object_right_behind_a_cover_is_not_absent() -> None:
    # The cover stands between the camera and the block: every ray from the camera meets it. But it does
    # not cover the block, which the views from around see (from above, past the cover's side).
    sensing = _cover_and_block((0.55, 0.0))
    assert sensing.sense()[R6] is T and not sensing.hidden[2]
    assert sensing.ray_blocked[sensing.ray_owner == 2].all()
    assert sensing.visibility.looked_around == 1


@pytest.mark.parametrize(("lift", "expected"), [(0.008, A), (0.040, T)])
def test_a_glimpse_under_a_lifted_cover_is_not_seeing_the_object(
    lift: float, expected: RelationValue
) -> None:
    """The cover, held, lifted 8 mm: its rim still reaches below the block's top, the camera sees under it
    only a glimpse (fewer than half the block's points, from anywhere). Lifted 4 cm, its rim has cleared
    the 3 cm block: seen."""
    built, ctl = _scene_built("uncover")
    at = _grasp(built, ctl)
    ctl.set_gripper(0.0)
    ctl.run(0.5)
    _move_tcp(built, ctl, at + [0, 0, lift], duration=0.5)
    cover, block = built.objects[Role.OBJ1], built.objects[Role.OBJ2]
    rim = cover.bottom_z(built.data)
    assert (rim < block.top_z(built.data)) is (expected is A), f"the rim at {rim * 1e3:.0f} mm"
    assert min(built.robot.touch(built.data)) > 1.0, "the cover is held"
    assert Sensing(built).sense()[R6] is expected


def test_an_object_outside_the_camera_view_is_absent() -> None:
    camera = {
        "pos": [0.5, 0.0, 1.0],
        "lookat": [0.5, 0.6, 1.0],
        "fovy": 40,
    }  # looks sideways, above the table
    built = code_scene({"obj1": _box("block", 0.5, 0.0)}, camera=camera)
    sensing = Sensing(built)
    assert sensing.sense()[R5] is A, "what the camera does not look at is not known to be there"
    assert sensing.visibility.looked_around == 0, "nor looked at from around"
    built = code_scene({"obj1": _box("block", 0.5, 0.0)})
    assert Sensing(built).sense()[R5] is T


@pytest.mark.parametrize(("gap", "expected"), [(0.002, T), (0.006, N)])
def test_vision_counts_a_gap_under_the_margin_as_touching(gap: float, expected: RelationValue) -> None:
    built = code_scene({"obj1": _box("a", 0.5, 0.0), "obj2": _box("b", 0.5, 0.04 + gap)})
    assert built.data.ncon == 8, "only the two boxes on the table touch: no contact between them"
    sensing = Sensing(built, sensors=(Sensor.VISION,) * 6)
    assert sensing.thresholds.contact_margin == pytest.approx(0.004)
    assert sensing.sense()[R4] is expected


def test_spoon_tip_in_the_soup() -> None:
    built, ctl = _scene_built("stir")
    sensing = Sensing(built)
    assert sensing.sense() == (N, N, N, T, N, T)
    soup, spoon = built.objects[Role.OBJ1], built.objects[Role.TOOL]
    tcp, _ = built.robot.tcp_pose(built.data)
    tip_below_tcp = tcp[2] - (spoon.position(built.data)[2] - spoon.half_size[2])
    target = soup.position(built.data)
    target[2] = soup.top_z(built.data) - 0.015 + tip_below_tcp
    _move_tcp(built, ctl, target + [0, 0, 0.06])
    assert sensing.sense()[R1] is N
    _move_tcp(built, ctl, target, duration=0.8)
    sensed = sensing.sense()
    assert sensed[R1] is T, "the tip is in the soup"
    assert sensed[R4] is T and sensed[R6] is T
    assert min(built.robot.touch(built.data)) > 5.0, "the spoon is still gripped"


@pytest.mark.parametrize(
    ("camera", "expected"), [(None, T), ({"pos": [0.5, 0.0, 1.0], "lookat": [0.5, 0.6, 1.0]}, A)]
)
def test_content_is_seen_when_its_container_is(
    camera: dict[str, Any] | None, expected: RelationValue
) -> None:
    bowl = {
        "name": "bowl",
        "shape": "container",
        "size": [0.14, 0.06],
        "pose": {"pos": [0.52, 0.0]},
        "mass": 0.4,
    }
    soup = {"name": "soup", "shape": "content", "in": "obj2", "fill": 0.6}
    extra = {"camera": camera} if camera else {}
    built = code_scene({"obj1": soup, "obj2": bowl}, **extra)
    sensing = Sensing(built)
    sensed = sensing.sense()
    assert sensed[R4] is expected, "soup in the bowl"
    assert sensed[R6] is expected, "bowl on the table"
    if expected is T:
        assert not sensing.ray_blocked.any(), "the soup does not hide its own bowl"


def test_force_sensor_feels_a_press_not_a_light_touch() -> None:
    built, ctl = _scene_built("poke")
    sensing = Sensing(built)
    assert sensing.sensors[R1] is Sensor.FORCE
    box = built.objects[Role.OBJ1]
    ctl.set_gripper(0.0)
    ctl.run(0.3)
    top = box.position(built.data)
    top[2] = box.top_z(built.data) + 0.02  # the fingertips are 2 cm below the TCP
    _move_tcp(built, ctl, top + [0, 0, 0.05])
    assert sensing.sense()[R1] is N
    _move_tcp(built, ctl, top + [0, 0, 0.003], duration=0.8)
    assert sensing.sense()[R1] is N, "3 mm above: no force"
    _move_tcp(built, ctl, top - [0, 0, 0.01], duration=0.5)  # the impedance presses 1 cm into the box
    assert sensing.sense()[R1] is T
    assert Sensing(built, sensors=(Sensor.VISION,) * 6).sense()[R1] is T


def test_position_sensor_is_proprioception() -> None:
    built, ctl = _scene_built("pick_place")
    sensing = Sensing(built, sensors=(Sensor.POSITION,) + (Sensor.VISION,) * 5)
    assert sensing.sense()[R1] is N
    _grasp(built, ctl)
    assert sensing.sense()[R1] is T, "the TCP lies between the open pads, inside the cup's box"


def test_a_force_read_every_tick_ends_at_half_its_threshold_and_restarts_after_a_pause() -> None:
    from secrun.sim.sensing import FORCE_MEMORY, FORCE_RELEASE

    built, ctl = _scene_built("poke")
    sensing = Sensing(built)
    threshold = built.action.thresholds.force
    box = built.objects[Role.OBJ1]
    gripper = built.model.body("gripper")
    ctl.set_gripper(0.0)
    ctl.run(0.3)
    top = box.position(built.data)
    top[2] = box.top_z(built.data) + 0.02  # the fingertips are 2 cm below the TCP
    _move_tcp(built, ctl, top + [0, 0, 0.05])
    _move_tcp(built, ctl, top + [0, 0, 0.003], duration=0.8)
    _move_tcp(built, ctl, top - [0, 0, 0.001], duration=0.5)  # about 6 N: pressing

    def push() -> float:
        """The box's push up on the hand [N], from the wrist sensor without the gripper's weight."""
        force, _ = built.robot.wrist_wrench(built.data)
        rot = built.data.site("wrist_ft").xmat.reshape(3, 3)
        return float((-rot @ force - gripper.subtreemass[0] * built.model.opt.gravity)[2])

    assert sensing.sense()[R1] is T and push() > 2 * threshold
    # Ease off slowly, sensing every tick, until the box pushes back with 3/4 of the threshold.
    q0 = ctl.q_ref.copy()
    q1 = built.ik.solve(top, tcp_down(), q_init=q0)
    n = round(1.0 / ctl.control_period)
    for i in range(1, n + 1):
        ctl.set_reference(q0 + i / n * (q1 - q0))
        ctl.tick()
        assert sensing.sense()[R1] is T, f"released at {push():.2f} N, above half the {threshold} N threshold"
        if push() < 0.75 * threshold:
            break
    assert FORCE_RELEASE * threshold < push() < 0.75 * threshold
    for _ in range(round(0.2 / ctl.control_period)):  # held there, read every tick: the push goes on
        ctl.tick()
        assert sensing.sense()[R1] is T
    assert Sensing(built).sense()[R1] is N, "a push starting now must reach the threshold"
    ctl.run(2 * FORCE_MEMORY)  # no reads for a while: the filter forgets, the push starts afresh
    assert FORCE_RELEASE * threshold < push() < threshold
    assert sensing.sense()[R1] is N


def _slide_out_from_under(built: BuiltScene, role: Role, dx: float) -> None:
    """Moves an object along the table by ``dx`` [m] (as the displace fault does): no contact changes."""
    obj = built.objects[role]
    joint = built.model.body_jntadr[obj.body]
    qpos = built.model.jnt_qposadr[joint]
    built.data.qpos[qpos] += dx
    mujoco.mj_forward(built.model, built.data)


def test_reset_rays_brings_the_next_ray_check_forward() -> None:
    built, _ = _scene_built("uncover")
    sensing = Sensing(built, hidden_every=10**6)  # one ray check, on the first call, then none
    assert sensing.sense()[R6] is A and sensing.hidden[2], "the block under the cover"
    _slide_out_from_under(built, Role.OBJ2, 0.12)  # on the table still: no relation's contact changes
    assert sensing.sense()[R6] is A, "no ray check since the block came out"
    sensing.reset_rays()
    assert sensing.sense()[R6] is T and not sensing.hidden[2], "seen again, on the table"
    assert sensing.sense()[R6] is T


def test_a_change_the_camera_sees_casts_the_rays_at_once() -> None:
    """An object lifted off what hides it (or taken away) is judged at the same sample: no stale A, no
    "apart" reading before the absence is seen."""
    built, ctl = _scene_built("uncover")
    sensing = Sensing(built, hidden_every=10**6)
    assert sensing.sense()[R6] is A
    at = _grasp(built, ctl)
    ctl.set_gripper(0.0)
    ctl.run(0.5)
    _move_tcp(built, ctl, at + [0, 0, 0.10])
    assert sensing.sense()[R6] is T and not sensing.hidden[2], "the cover left the table: looked again"
