"""The primitives on the real robot scene plus boxes added with MjSpec: real contacts, no welds."""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import mujoco
import numpy as np
import pytest

from secrun.exceptions import PrimitiveError
from secrun.paths import ACTIONS, SCENES
from secrun.primitives.move import POSITION_TOLERANCE
from secrun.sim import IK, Controller, Robot, scene_spec
from secrun.sim.assembly import compile_model
from secrun.sim.controller import CONTROL_PERIOD
from secrun.sim.ik import tcp_down
from secrun.sim.objects import SceneObject
from secrun.sim.primitives import (
    PRIMITIVES,
    ExertPrimitive,
    PrimitiveContext,
    SimPrimitive,
    build,
    resolve,
    run_primitives,
)
from secrun.sim.primitives.cartesian import ANGULAR_LIMITS, LINEAR_LIMITS, CartesianLine
from secrun.sim.primitives.positions import yaw_of
from secrun.sim.primitives.shapes import period_dmp, rollout, template
from secrun.sim.scene import BuiltScene, build_scene, settle
from secrun.sim.sensing import Sensing
from secrun.spec import (
    PRIMITIVE_NAMES,
    Action,
    Capability,
    Close,
    Exert,
    Grasp,
    Motion,
    Move,
    Open,
    Position,
    RelationValue,
    Role,
    Shape,
    Thresholds,
    Ungrasp,
    load_action,
    load_scene_file,
    primitive_of,
)
from secrun.spec.hand import GRASP_DEPTH
from secrun.spec.robot import load_robot

BOX_HALF = np.array([0.025, 0.02, 0.025])  # 5 cm tall, 4 cm across its narrow side
SUPPORT_HALF = np.array([0.05, 0.05, 0.05])
GOAL = np.array([0.5, 0.2, 0.0])
ACTION_FILES = sorted(ACTIONS.glob("*.yaml"))


@dataclass
class Box:
    role: Role
    name: str
    at: tuple[float, float]
    half: np.ndarray
    mass: float
    capabilities: tuple[Capability, ...]
    yaw: float = 0.0


@dataclass
class World:
    ctx: PrimitiveContext
    log: list[dict[str, np.ndarray | float | str]] = field(default_factory=list)

    def run(self, prims: list[SimPrimitive], max_time: float = 20.0) -> float:
        def record(prim: SimPrimitive) -> None:
            ctx = self.ctx
            entry: dict[str, np.ndarray | float | str] = {
                "label": prim.label,
                "tcp": ctx.robot.tcp_pose(ctx.data)[0],
                "qdot": ctx.robot.qdot(ctx.data).copy(),
                "touch": np.array(ctx.robot.touch(ctx.data)),
            }
            reference = getattr(prim, "reference", None)
            if reference is not None:
                entry["reference"] = reference[0].copy()
            self.log.append(entry)

        return run_primitives(prims, self.ctx.controller, max_time, record)

    def build(self, *specs: object) -> list[SimPrimitive]:
        return [build(spec, self.ctx) for spec in specs]  # type: ignore[arg-type]

    def pos(self, role: Role) -> np.ndarray:
        return self.ctx.objects[role].position(self.ctx.data)


def make_world(*boxes: Box) -> World:
    """The robot scene plus free boxes; the table body is moved to its top's centre so SceneObject works."""
    spec = scene_spec()
    table = spec.body("table")
    centre = np.array([0.35, 0.0, -0.025])
    for geom in table.geoms:
        geom.pos = np.asarray(geom.pos) - centre
    table.pos = centre
    for box in boxes:
        body = spec.worldbody.add_body(
            name=box.name,
            pos=[box.at[0], box.at[1], box.half[2]],
            quat=[np.cos(box.yaw / 2), 0, 0, np.sin(box.yaw / 2)],
        )
        body.add_freejoint()
        body.add_geom(name=box.name, type=mujoco.mjtGeom.mjGEOM_BOX, size=box.half, mass=box.mass)
    model = compile_model(spec)
    data = mujoco.MjData(model)
    mujoco.mj_resetDataKeyframe(model, data, model.key("home").id)
    mujoco.mj_forward(model, data)
    robot = Robot(model)
    controller = Controller(robot, data)
    objects = {
        Role.PLACE: SceneObject(
            Role.PLACE,
            "table",
            model.body("table").id,
            (model.geom("table_top").id,),
            "box",
            np.array([0.65, 0.6, 0.025]),
            (Capability.SURFACE,),
        )
    }
    for box in boxes:
        objects[box.role] = SceneObject(
            box.role,
            box.name,
            model.body(box.name).id,
            (model.geom(box.name).id,),
            "box",
            box.half,
            box.capabilities,
        )
    pos, rot = robot.kinematics.tcp_pose(robot.home)
    home = np.eye(4)
    home[:3, :3], home[:3, 3] = rot, pos
    ctx = PrimitiveContext(
        model,
        data,
        robot,
        controller,
        IK(robot),
        objects,
        GOAL.copy(),
        home,
        Thresholds(),
        controller.control_period,
        np.random.default_rng(0),
        positions={"above_obj1": Position(over="obj1", height=0.1)},
    )
    return World(ctx)


def cube(at: tuple[float, float] = (0.55, 0.0), yaw: float = 0.0) -> Box:
    return Box(Role.OBJ1, "box", at, BOX_HALF, 0.3, (Capability.GRASPABLE,), yaw)


def support(at: tuple[float, float] = (0.5, -0.2)) -> Box:
    return Box(Role.OBJ2, "support", at, SUPPORT_HALF, 1.0, (Capability.SUPPORT,))


def wrist_force(ctx: PrimitiveContext, mass: float) -> np.ndarray:
    """The contact force on the gripper from the wrist sensor [N], world axes (gripper weight removed)."""
    f_sensor, _ = ctx.robot.wrist_wrench(ctx.data)
    rot = ctx.data.site("wrist_ft").xmat.reshape(3, 3)
    return -rot @ f_sensor - mass * ctx.model.opt.gravity


# --- factory ------------------------------------------------------------------------------------------


def test_every_spec_primitive_has_a_simulated_one() -> None:
    assert tuple(PRIMITIVES) == PRIMITIVE_NAMES


@pytest.mark.parametrize("path", ACTION_FILES, ids=[p.stem for p in ACTION_FILES])
def test_every_output_of_every_action_builds(path: Path) -> None:
    world = make_world(cube())
    action = load_action(path)
    for items in action.states.values():
        for item in items:
            spec = primitive_of(item)
            prim = build(spec, world.ctx)
            assert isinstance(prim, PRIMITIVES[spec.kind])  # type: ignore[arg-type]
            assert prim.label == spec.label


# --- positions ----------------------------------------------------------------------------------------


def test_home_resolves_to_the_home_tcp() -> None:
    world = make_world(cube())
    target = resolve("home", world.ctx)
    assert target.pos == pytest.approx(world.ctx.home_tcp[:3, 3])


def test_named_position_is_looked_up() -> None:
    world = make_world(cube())
    assert resolve("above_obj1", world.ctx).pos == pytest.approx([0.55, 0.0, 0.05 + 0.1], abs=1e-6)


@pytest.mark.parametrize(
    ("position", "expected"),
    [
        (Position(over="obj1", height=0.1), [0.55, 0.0, 0.05 + 0.1]),
        (Position(over="obj2", height=0.05, offset=(0.01, 0, 0)), [0.51, -0.2, 0.10 + 0.05]),
        (Position(at="obj1"), [0.55, 0.0, 0.05 - GRASP_DEPTH]),
        (Position(at="obj1", height=0.15), [0.55, 0.0, 0.05 - GRASP_DEPTH + 0.15]),
        (Position(onto="obj2"), [0.5, -0.2, 0.10]),
        (Position(onto="goal", height=0.06), [*GOAL[:2], 0.06]),
        (Position(over="goal"), list(GOAL)),
        (Position(covering="obj2"), [0.5, -0.2, 0.0]),
        # behind the box (x half 0.025) on the far side from the goal: along u = unit(goal - box)
        (Position(behind="obj1", toward="goal", gap=0.02), "behind"),
        (Position(behind="obj1", toward="goal", gap=0.0, arrived=True), "arrived"),
    ],
    ids=lambda v: v.describe() + (" arrived" if v.arrived else "") if isinstance(v, Position) else "",
)
def test_positions_resolve_with_an_empty_hand(position: Position, expected: list[float] | str) -> None:
    world = make_world(cube(), support())
    target = resolve(position, world.ctx)
    if isinstance(expected, str):
        box = np.array([0.55, 0.0])
        u = (GOAL[:2] - box) / np.linalg.norm(GOAL[:2] - box)
        # the support function of the box (half sizes 0.025, 0.02, yaw 0) along u
        extent = abs(u[0]) * BOX_HALF[0] + abs(u[1]) * BOX_HALF[1]
        start = GOAL[:2] if expected == "arrived" else box
        xy = start - (extent + position.gap + load_robot().hand.pad_half_width) * u
        assert target.pos == pytest.approx([*xy, BOX_HALF[2]], abs=1e-6)
        assert target.rot[:, 0] @ np.append(u, 0) == pytest.approx(-1.0, abs=1e-9) or target.rot[
            :, 0
        ] @ np.append(u, 0) == pytest.approx(1.0, abs=1e-9)
    else:
        assert target.pos == pytest.approx(expected, abs=1e-6)
    assert target.rot[:, 2] == pytest.approx([0, 0, -1], abs=1e-9), "the gripper points down"


@pytest.mark.parametrize("yaw_deg", [0.0, 30.0, 90.0, -60.0])
def test_grasp_closes_across_the_narrow_side(yaw_deg: float) -> None:
    world = make_world(cube(yaw=np.radians(yaw_deg)))
    target = resolve(Position(at="obj1"), world.ctx)
    box_rot = world.ctx.objects[Role.OBJ1].rotation(world.ctx.data)
    narrow_axis = box_rot[:, 1]  # half size 0.02 along body y, 0.025 along x
    assert abs(target.rot[:, 1] @ narrow_axis) == pytest.approx(1.0, abs=1e-9), "finger stroke across it"
    assert abs(np.degrees(yaw_of(target.rot))) <= 90.0 + 1e-9, "the wrist turns at most a quarter turn"


def test_onto_accounts_for_the_held_object() -> None:
    world = make_world(cube(), support())
    prims = world.build(
        Open(),
        Move(to="above_obj1"),
        Move(to=Position(at="obj1")),
        Grasp(),
        Move(to=Position(at="obj1", height=0.2)),
    )
    world.run(prims)
    ctx = world.ctx
    tcp = ctx.robot.tcp_pose(ctx.data)[0]
    box = ctx.objects[Role.OBJ1]
    hang = tcp[2] - box.bottom_z(ctx.data)  # TCP height above the held box's bottom
    target = resolve(Position(onto="obj2"), ctx)
    assert target.pos[2] == pytest.approx(ctx.objects[Role.OBJ2].top_z(ctx.data) + hang, abs=1e-6)
    offset = tcp[:2] - box.position(ctx.data)[:2]
    assert target.pos[:2] == pytest.approx(np.array([0.5, -0.2]) + offset, abs=1e-6)


def test_unknown_position_and_unbound_role_are_named() -> None:
    world = make_world(cube())
    with pytest.raises(PrimitiveError, match=r"unknown position 'nowhere' \(known: home, above_obj1\)"):
        build(Move(to="nowhere"), world.ctx).start()
    with pytest.raises(PrimitiveError, match=r"role obj2 is not bound in this scene \(bound: place, obj1\)"):
        build(Move(to=Position(over="obj2")), world.ctx).start()
    world.ctx.goal = None
    with pytest.raises(PrimitiveError, match="no goal point"):
        build(Move(to=Position(onto="goal")), world.ctx).start()


# --- move ---------------------------------------------------------------------------------------------


def test_line_move_is_jerk_limited_and_reaches_the_target() -> None:
    world = make_world(cube())
    move = build(Move(to=Position(over="goal", height=0.15)), world.ctx)
    world.run([move])
    ctx = world.ctx
    target = move.target  # type: ignore[attr-defined]
    assert np.linalg.norm(ctx.robot.tcp_pose(ctx.data)[0] - target.pos) < POSITION_TOLERANCE
    ref = np.array([e["reference"] for e in world.log])
    dt = ctx.dt
    vel = np.diff(ref, axis=0) / dt
    acc = np.diff(vel, axis=0) / dt
    jerk = np.diff(acc, axis=0) / dt
    v_max, a_max, j_max = LINEAR_LIMITS
    # Cartesian limits; finite differences average within a tick, so they never exceed the true peaks
    speed = np.linalg.norm(vel, axis=1)
    assert speed.max() <= v_max * 1.001
    assert np.linalg.norm(acc, axis=1).max() <= a_max * 1.001
    assert np.linalg.norm(jerk, axis=1).max() <= j_max * 1.001
    assert speed.max() > 0.9 * v_max, "the move is long enough to cruise at the speed limit"
    qdot = np.array([e["qdot"] for e in world.log])
    assert (np.abs(qdot) <= ctx.robot.limits.velocity).all(), "a joint velocity limit was violated"
    # a straight line: every reference point lies on the start-goal segment
    start, end = ref[0], target.pos
    axis = (end - start) / np.linalg.norm(end - start)
    off_line = (ref - start) - np.outer((ref - start) @ axis, axis)
    assert np.linalg.norm(off_line, axis=1).max() < 1e-6


def test_orientation_is_interpolated_with_the_position() -> None:
    start_pos, start_rot = np.array([0.5, 0.0, 0.2]), tcp_down(0.0)
    goal_pos, goal_rot = np.array([0.5, 0.1, 0.2]), tcp_down(np.radians(60))
    line = CartesianLine(start_pos, start_rot, goal_pos, goal_rot, CONTROL_PERIOD)
    progress, angles = [], []
    while not line.finished:
        pos, rot = line.step()
        progress.append((pos[1] - start_pos[1]) / 0.1)
        angles.append(yaw_of(rot) / np.radians(60))
        assert rot[:, 2] == pytest.approx([0, 0, -1], abs=1e-9)
    assert angles[-1] == pytest.approx(1.0, abs=1e-6)
    assert np.array(angles) == pytest.approx(np.array(progress), abs=0.02), "time-synchronised: in step"
    assert np.abs(np.diff(angles)).max() * np.radians(60) / CONTROL_PERIOD <= ANGULAR_LIMITS[0] * 1.001


@pytest.mark.parametrize("seed", range(4))
def test_a_planned_line_has_the_very_samples_of_stepping_it(seed: int) -> None:
    """``samples()`` (ruckig offline, read at its own clock, positions and rotations at once) returns what
    ``step()`` returns call after call: same count, same poses, the goal at rest last."""
    rng = np.random.default_rng(seed)
    for _ in range(25):
        start_pos = rng.uniform(-0.5, 0.5, 3)
        goal_pos = start_pos + rng.uniform(-0.4, 0.4, 3) * (rng.random() < 0.9)  # some only turn
        start_rot = tcp_down(rng.uniform(-np.pi, np.pi))
        goal_rot = start_rot @ tcp_down(rng.uniform(-np.pi, np.pi)) @ tcp_down(0.0).T
        speed = None if rng.random() < 0.5 else float(rng.uniform(0.05, 0.4))
        planned = CartesianLine(start_pos, start_rot, goal_pos, goal_rot, CONTROL_PERIOD, speed)
        stepped = CartesianLine(start_pos, start_rot, goal_pos, goal_rot, CONTROL_PERIOD, speed)
        positions, rotations = planned.samples()
        steps = []
        while not stepped.finished:
            steps.append(tuple(np.copy(x) for x in stepped.step()))
        assert len(positions) == len(steps) > 0
        assert positions == pytest.approx(np.array([p for p, _ in steps]), abs=1e-12)
        assert rotations == pytest.approx(np.array([r for _, r in steps]), abs=1e-12)
        assert positions[-1] == pytest.approx(goal_pos, abs=1e-12)
        assert planned.finished and planned.duration == pytest.approx(stepped.duration)


def test_unreachable_target_fails_before_motion() -> None:
    world = make_world(cube())
    q0 = world.ctx.robot.q(world.ctx.data).copy()
    move = build(Move(to=Position(over="obj1", height=0.1, offset=(1.2, 0.0, 0.0))), world.ctx)
    with pytest.raises(
        PrimitiveError,
        match=r"move\(over obj1 \+0\.1 m\): target over obj1 \+0\.1 m is unreachable.*misses by \d+\.\d mm",
    ):
        move.start()
    assert world.ctx.data.time == 0.0
    assert world.ctx.robot.q(world.ctx.data) == pytest.approx(q0)
    assert world.ctx.controller.q_ref == pytest.approx(q0)


# --- hand ---------------------------------------------------------------------------------------------


def test_pick_lifts_the_box_by_friction_and_ungrasp_puts_it_down() -> None:
    world = make_world(cube())
    z0 = world.pos(Role.OBJ1)[2]
    world.run(
        world.build(
            Open(),
            Move(to="above_obj1"),
            Move(to=Position(at="obj1")),
            Grasp(),
            Move(to=Position(at="obj1", height=0.15)),
        )
    )
    ctx = world.ctx
    assert world.pos(Role.OBJ1)[2] - z0 == pytest.approx(0.15, abs=0.01), "lifted with the hand"
    left, right = ctx.robot.touch(ctx.data)
    assert left > 1.0 and right > 1.0
    active = [ctx.model.equality(i).name for i in range(ctx.model.neq) if ctx.data.eq_active[i]]
    assert active == ["finger_coupling"], "no weld: the finger coupling is the only active equality"
    world.run(world.build(Move(to=Position(onto="goal")), Ungrasp()))
    assert ctx.robot.touch(ctx.data) == (0.0, 0.0)
    world.run(world.build(Move(to=Position(over="goal", height=0.1))))
    box = world.pos(Role.OBJ1)
    assert box[:2] == pytest.approx(GOAL[:2], abs=0.01), "put down at the goal"
    assert box[2] == pytest.approx(BOX_HALF[2], abs=0.002), "standing on the table"


def test_grasp_on_nothing_ends_and_says_so() -> None:
    """Closing on nothing is not the primitive's error: the grasp ends (quickly), the pads feel nothing,
    and the tactile relation left at N is the monitor's postcondition failure (seed 002 §III case 2)."""
    world = make_world(cube())
    *moves, grasp = world.build(Open(), Move(to=Position(over="goal", height=0.05)), Grasp())
    world.run(moves)
    took = world.run([grasp])
    assert took < 2.0, f"the grasp gave up after {took:.2f} s"
    assert grasp.shortfall.startswith("closed on nothing: the fingers stopped at"), grasp.shortfall  # type: ignore[attr-defined]
    assert "no pad touches" in grasp.shortfall  # type: ignore[attr-defined]
    assert world.ctx.robot.touch(world.ctx.data) == (0.0, 0.0)


@pytest.mark.parametrize("width", [None, 0.06])
def test_open_and_close(width: float | None) -> None:
    world = make_world(cube())
    world.run(world.build(Close()))
    assert world.ctx.robot.opening(world.ctx.data) < 0.002
    world.run(world.build(Open(width=width)))
    assert world.ctx.robot.opening(world.ctx.data) == pytest.approx(width or 0.10, abs=0.002)


# --- exert --------------------------------------------------------------------------------------------


@pytest.mark.parametrize("force", [5.0, 15.0])
def test_exert_on_the_table_reaches_the_force(force: float) -> None:
    world = make_world(cube())
    world.run(world.build(Close(), Move(to=Position(over="goal", height=0.06))))
    exert = build(Exert(force=force, duration=1.5, approach_speed=0.03), world.ctx)
    mass = float(world.ctx.model.body("gripper").subtreemass[0])
    measured: list[float] = []

    def sample(prim: SimPrimitive) -> None:
        if isinstance(prim, ExertPrimitive) and prim.pressing_time > 1.0:
            measured.append(float(wrist_force(world.ctx, mass)[2]))

    run_primitives([exert], world.ctx.controller, 10.0, sample)
    assert exert.contact_point is not None  # type: ignore[attr-defined]
    assert len(measured) >= round(0.4 / world.ctx.dt), "pressed for the last 0.5 s of the 1.5 s"
    # Measured: the mean is 0.2-0.5 % under the command (3-20 N) and no sample strays more than 0.8 %; the
    # bounds leave a few times that for other poses and numerics.
    assert np.mean(measured) == pytest.approx(force, rel=0.02)
    assert np.abs(np.array(measured) - force).max() <= 0.05 * force, "a steady press, not swings averaged"


def test_exert_with_a_saw_motion_strokes_along_x() -> None:
    world = make_world(cube())
    world.run(world.build(Close(), Move(to=Position(over="goal", height=0.04))))
    motion = Motion(shape=Shape.SAW, amplitude=0.04, repetitions=2)
    world.log.clear()
    world.run(world.build(Exert(force=8.0, duration=2.0, motion=motion)))
    tcp = np.array([e["tcp"] for e in world.log])
    reference = np.array([e["reference"] for e in world.log])
    # The commanded stroke is the amplitude (the learnt period's peak-to-peak is 39.8 mm).
    assert np.ptp(reference[:, 0]) == pytest.approx(0.04, abs=0.001)
    # The TCP overshoots each reversal by 2-4 mm (measured 45.8 mm for the 40 mm stroke): at the turn the
    # joint-space controller lags the reference while the pads drag on the table, so the bound above is
    # loose on purpose. It never falls short of the stroke.
    assert 0.04 - 0.002 <= np.ptp(tcp[:, 0]) <= 0.04 + 0.008
    assert np.ptp(tcp[:, 1]) < 0.003, "a stroke along x only (measured 1.8 mm sideways)"


def test_exert_without_contact_ends_after_its_approach() -> None:
    """An approach that meets nothing ends after MAX_APPROACH; the monitor judges the relation it missed."""
    world = make_world(cube())
    world.run(world.build(Move(to=Position(over="goal", height=0.1))))
    (exert,) = world.build(Exert(force=5.0, direction="up", approach_speed=0.1))
    start = world.ctx.robot.tcp_pose(world.ctx.data)[0]
    world.run([exert])
    assert exert.shortfall.startswith("no contact within 0.30 m up"), exert.shortfall  # type: ignore[attr-defined]
    assert exert.contact_point is None  # type: ignore[attr-defined]
    rise = world.ctx.robot.tcp_pose(world.ctx.data)[0][2] - start[2]
    assert rise == pytest.approx(0.30, abs=0.02), "it went its whole approach, then stopped"


# --- shapes -------------------------------------------------------------------------------------------


@pytest.mark.parametrize("shape", [Shape.CIRCLE, Shape.SAW, Shape.CHOP])
def test_learnt_shape_reproduces_its_template(shape: Shape) -> None:
    dt, duration, amplitude = CONTROL_PERIOD, 1.5, 0.04
    dmp = period_dmp(shape, amplitude, duration, dt)
    _, raw = dmp.open_loop()
    assert raw[0] == pytest.approx(raw[-1], abs=1e-3), "the learnt period ends where it starts by itself"
    path = rollout(dmp, 2)
    one = template(shape, amplitude, np.linspace(0, 1, 400))
    assert np.ptp(path, axis=0) == pytest.approx(np.ptp(one, axis=0), abs=0.003)
    assert len(path) == 2 * round(duration / dt) + 1


def test_circle_move_traces_n_loops() -> None:
    world = make_world(cube())
    centre = Position(over="goal", height=0.1)
    world.run(world.build(Move(to=centre)))
    world.log.clear()
    move = build(Move(to=centre, shape=Shape.CIRCLE, amplitude=0.04, duration=1.5, repetitions=3), world.ctx)
    world.run([move])
    c = np.array([*GOAL[:2], 0.1])
    tcp = np.array([e["tcp"] for e in world.log])
    on_circle = tcp[np.linalg.norm(tcp[:, :2] - c[:2], axis=1) > 0.02]
    angle = np.unwrap(np.arctan2(on_circle[:, 1] - c[1], on_circle[:, 0] - c[0]))
    assert (angle[-1] - angle[0]) / (2 * np.pi) == pytest.approx(3.0, abs=0.1)
    radius = np.linalg.norm(on_circle[:, :2] - c[:2], axis=1)
    assert np.median(radius) == pytest.approx(0.04, abs=0.003)
    assert np.ptp(tcp[:, 2]) < 0.005, "a horizontal circle"
    qdot = np.array([e["qdot"] for e in world.log])
    assert (np.abs(qdot) <= world.ctx.robot.limits.velocity).all()


def test_shaped_move_checks_its_path_before_motion() -> None:
    world = make_world(cube())
    far = Position(
        over="obj1", height=0.1, offset=(0.27, 0.0, 0.0)
    )  # the centre is reachable, the circle not
    with pytest.raises(PrimitiveError, match="unreachable"):
        build(Move(to=far, shape=Shape.CIRCLE, amplitude=0.3, repetitions=2), world.ctx).start()
    assert world.ctx.data.time == 0.0


# --- every action's outputs in its default scene --------------------------------------------------------

SCENED = [p for p in ACTION_FILES if (SCENES / p.name).is_file()]


def scene_built(name: str, seed: int | None = None) -> tuple[Action, BuiltScene, PrimitiveContext]:
    """An action, its scene (randomised variant ``seed``, or the nominal one) built and settled, and the
    primitives' context in it."""
    action = load_action(ACTIONS / f"{name}.yaml")
    rng = None if seed is None else np.random.default_rng(seed)
    built = build_scene(load_scene_file(SCENES / f"{name}.yaml"), action, rng)
    return action, built, PrimitiveContext.for_scene(built, settle(built), action)


def scene_context(name: str, seed: int | None = None) -> tuple[Action, PrimitiveContext]:
    action, _, ctx = scene_built(name, seed)
    return action, ctx


@dataclass
class _Watch:
    """Called on every control tick: reads the relations until they are ``expected`` (then ``seen``)."""

    sensing: Sensing | None
    expected: tuple[RelationValue, ...]
    seen: bool = False

    def __call__(self, _: object) -> None:
        if self.sensing is not None and not self.seen:
            self.seen = self.sensing.sense() == self.expected


def run_outputs(action: Action, ctx: PrimitiveContext, built: BuiltScene | None = None) -> None:
    """Runs each state's outputs in turn. Given the scene, checks that during each state's outputs the
    sensors read the chain's next column: the outputs made the change the state exists for.

    The column is read on every control tick, as the machine reads it, and it counts once it is seen: a
    force-sensed touch (poke's light press) holds only while the hand presses, and the machine moves on
    the moment it is felt, so after the press has ended it may well read N again.
    """
    sensing = None if built is None else Sensing(built, hidden_every=1)  # every read casts its rays
    columns = action.sec.columns()
    for i, (state, items) in enumerate(action.states.items()):
        watch = _Watch(sensing, columns[i + 1])
        run_primitives([build(primitive_of(item), ctx) for item in items], ctx.controller, 60.0, watch)
        if sensing is not None and not watch.seen:
            sensed = sensing.sense()
            assert sensed == columns[i + 1], (
                f"{state}'s outputs never made the chain's column {i + 2} "
                f"({' '.join(v.value for v in columns[i + 1])}); after them the relations are "
                f"{' '.join(v.value for v in sensed)}"
            )
    assert [w.number for w in ctx.data.warning] == [0] * len(ctx.data.warning), "MuJoCo warned"


@pytest.mark.parametrize("path", SCENED, ids=[p.stem for p in SCENED])
def test_every_action_runs_its_outputs_in_its_default_scene(path: Path) -> None:
    action, built, ctx = scene_built(path.stem)
    run_outputs(action, ctx, built)
    assert np.linalg.norm(ctx.robot.tcp_pose(ctx.data)[0] - ctx.home_tcp[:3, 3]) < POSITION_TOLERANCE


@pytest.mark.slow
@pytest.mark.parametrize("seed", range(5))
@pytest.mark.parametrize("path", SCENED, ids=[p.stem for p in SCENED])
def test_every_action_runs_its_outputs_in_randomised_scenes(path: Path, seed: int) -> None:
    action, built, ctx = scene_built(path.stem, seed)
    run_outputs(action, ctx, built)
    assert np.linalg.norm(ctx.robot.tcp_pose(ctx.data)[0] - ctx.home_tcp[:3, 3]) < POSITION_TOLERANCE


def test_put_on_puts_the_cup_on_the_bucket() -> None:
    action, ctx = scene_context("put_on")
    run_outputs(action, ctx)
    cup, bucket = ctx.objects[Role.OBJ1], ctx.objects[Role.OBJ2]
    assert cup.bottom_z(ctx.data) == pytest.approx(bucket.top_z(ctx.data), abs=0.003)
    assert np.linalg.norm(cup.position(ctx.data)[:2] - bucket.position(ctx.data)[:2]) < 0.015


def test_push_brings_the_box_to_the_goal() -> None:
    action, ctx = scene_context("push")
    assert ctx.goal is not None
    run_outputs(action, ctx)
    box = ctx.objects[Role.OBJ1].position(ctx.data)
    assert np.linalg.norm(box[:2] - ctx.goal[:2]) < 0.02


def test_a_held_tools_tip_is_the_working_point() -> None:
    action, ctx = scene_context("stir")
    tool, soup = ctx.objects[Role.TOOL], ctx.objects[Role.OBJ1]
    move = build(Move(to="in_liquid"), ctx)
    run_primitives([build(Move(to="above_obj2"), ctx), move], ctx.controller, 10.0)
    tip = tool.position(ctx.data)[2] - tool.half_size[2]  # the spoon hangs straight down from the pads
    assert tip == pytest.approx(soup.top_z(ctx.data) - 0.02, abs=POSITION_TOLERANCE)
    assert tool.position(ctx.data)[:2] == pytest.approx(soup.position(ctx.data)[:2], abs=POSITION_TOLERANCE)


def test_stirring_circle_stays_inside_the_bowl() -> None:
    action, ctx = scene_context("stir")
    spoon, bowl = ctx.objects[Role.TOOL], ctx.objects[Role.OBJ2]
    bowl_before = bowl.position(ctx.data)
    run_primitives(
        [build(Move(to="above_obj2"), ctx), build(Move(to="in_liquid"), ctx)], ctx.controller, 10.0
    )
    stir = Move(to="in_liquid", shape=Shape.CIRCLE, duration=2.0, repetitions=3)
    radii: list[float] = []

    def sample(_: SimPrimitive) -> None:
        radii.append(float(np.linalg.norm(spoon.position(ctx.data)[:2] - bowl.position(ctx.data)[:2])))

    run_primitives([build(stir, ctx)], ctx.controller, 20.0, sample)
    assert bowl.inner_radius is not None
    assert max(radii) + float(np.linalg.norm(spoon.half_size[:2])) < bowl.inner_radius, (
        "the spoon hits the wall"
    )
    assert max(radii) > 0.5 * bowl.inner_radius, "it stirs, not just dips"
    assert np.linalg.norm(bowl.position(ctx.data) - bowl_before) < 0.002, "the bowl stays put"


def test_an_interrupted_move_stops_where_it_is() -> None:
    world = make_world(cube())
    ctx = world.ctx
    move = build(Move(to=Position(over="goal", height=0.15)), ctx)
    move.start()
    for _ in range(40):
        move.step()
        ctx.controller.tick()
    moving = np.abs(ctx.robot.qdot(ctx.data)).max()
    move.stop()
    held = ctx.controller.q_ref.copy()
    ctx.controller.run(0.8)
    assert moving > 0.1, "it was under way"
    assert np.abs(ctx.robot.qdot(ctx.data)).max() < 0.01, "and came to rest"
    assert ctx.controller.q_ref == pytest.approx(held)
    assert np.abs(ctx.robot.q(ctx.data) - held).max() < 2e-3


def test_public_names_resolve() -> None:
    import secrun.sim.primitives as primitives

    assert all(hasattr(primitives, name) for name in primitives.__all__)


def test_a_dmp_from_free_weights_closes_so_repetitions_chain() -> None:
    weights = ((0.0,) * 5 + (300.0,) * 5, (0.0,) * 10, (50.0, -50.0) * 5)
    path = rollout(period_dmp(Shape.DMP, 0.0, 1.0, CONTROL_PERIOD, weights), 3)
    assert path[0] == pytest.approx(path[-1], abs=1e-12)
    assert np.linalg.norm(np.diff(path, axis=0), axis=1).max() < 0.01, "no jump between repetitions"
    assert np.ptp(path[:, 0]) > 0.01, "the weights shape the path"


@pytest.mark.parametrize("period", [0.01, CONTROL_PERIOD])
def test_hand_and_exert_do_not_depend_on_the_control_tick(period: float) -> None:
    """Stall speed, hold times and the exert force filter are in seconds: a 10 ms tick behaves as 20 ms."""
    world = make_world(cube())
    ctx = world.ctx
    ctx.controller, ctx.dt = Controller(ctx.robot, ctx.data, control_period=period), period
    world.run(world.build(Open(), Move(to=Position(at="obj1"))))
    # The pads close on the 4 cm box and stop: stalled, not timed out (measured 0.11 s at 10 ms, 0.14 s
    # at 20 ms; the rest is HOLD_TIME rounded up to whole ticks).
    closing = world.run(world.build(Close()))
    assert ctx.robot.opening(ctx.data) == pytest.approx(2 * BOX_HALF[1], abs=0.001)
    assert closing <= 0.2, f"the close took {closing:.2f} s: the stall was not seen"
    world.run(world.build(Open(), Move(to=Position(at="obj1", height=0.08)), Close()))
    world.run(world.build(Move(to=Position(over="goal", height=0.06))))
    exert = build(Exert(force=10.0, duration=1.5, approach_speed=0.03), ctx)
    mass = float(ctx.model.body("gripper").subtreemass[0])
    measured: list[float] = []

    def sample(prim: SimPrimitive) -> None:
        if isinstance(prim, ExertPrimitive) and prim.pressing_time > 1.0:
            measured.append(float(wrist_force(ctx, mass)[2]))

    run_primitives([exert], ctx.controller, 10.0, sample)
    assert len(measured) >= round(0.4 / period)
    assert np.mean(measured) == pytest.approx(10.0, rel=0.02)
    assert np.abs(np.array(measured) - 10.0).max() <= 0.5, "a steady press at either tick"
