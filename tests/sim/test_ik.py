"""mink IK of the TCP: coverage of the table-top workspace, and misses that say why.

Every solution is checked with Pinocchio (an independent FK), not with the solver's own residual. The coverage
figure is the test's ``ik_coverage`` user property (in ``--junitxml`` output and on each report's
``user_properties``) and part of the message when the coverage falls short.
"""

from __future__ import annotations

import itertools
import re
from collections import Counter

import mujoco
import numpy as np
import pytest

from secrun.exceptions import PrimitiveError
from secrun.sim import IK, Robot, load_scene, tcp_down
from secrun.sim.controller import CONTROL_PERIOD
from secrun.sim.ik import ANGLE_TOLERANCE, POSITION_TOLERANCE, describe_pose
from secrun.sim.robot import TABLE_TOP_Z

#: Fingertips this far above the table at the lowest grid height [m].
TABLE_CLEARANCE = 0.005
MISS = re.compile(
    r"cannot reach (?P<target>TCP \(.+\) m with tool axis \(.+\) and stroke axis \(.+\)): the closest pose "
    r"misses by (?P<mm>[\d.]+) mm and (?P<deg>[\d.]+) deg \((?P<reason>.+)\)$"
)


@pytest.fixture(scope="module")
def robot() -> Robot:
    model, _ = load_scene()
    return Robot(model)


@pytest.fixture(scope="module")
def ik(robot: Robot) -> IK:
    return IK(robot)


def _fingertip_depth(robot: Robot) -> float:
    """How far the fingertips reach below the TCP along the tool axis [m], read from the model at home."""
    model = robot.model
    data = mujoco.MjData(model)
    mujoco.mj_resetDataKeyframe(model, data, model.key("home").id)
    mujoco.mj_forward(model, data)
    lowest = min(
        data.geom_xpos[g][2] - model.geom_size[g][2]
        for g in (model.geom("left_finger_collision").id, model.geom("right_finger_collision").id)
    )
    return float(data.site_xpos[robot.tcp_site][2] - lowest)


def _grid(robot: Robot, nx: int, ny: int, nz: int, yaws: tuple[float, ...]) -> list[tuple[np.ndarray, float]]:
    """Top-grasp targets over the workspace, from fingertips just above the table to the maximum height."""
    z_low = TABLE_TOP_Z + _fingertip_depth(robot) + TABLE_CLEARANCE
    workspace = robot.description.workspace
    axes = (
        np.linspace(*workspace.x, nx),
        np.linspace(*workspace.y, ny),
        np.linspace(z_low, TABLE_TOP_Z + workspace.max_height, nz),
    )
    return [(np.array(p), yaw) for p in itertools.product(*axes) for yaw in yaws]


def _coverage(robot: Robot, ik: IK, targets: list[tuple[np.ndarray, float]]) -> tuple[float, str]:
    """Solves every target; checks each hit with Pinocchio and each miss's message.

    Returns the fraction reached and a summary: the figure and the misses counted by reason.
    """
    kin = robot.kinematics
    hits, reasons = 0, Counter()
    for pos, yaw in targets:
        rot = tcp_down(yaw)
        try:
            q = ik.solve(pos, rot, label="move(grid)")
        except PrimitiveError as err:
            match = MISS.search(str(err))
            assert match, f"miss without target, residual and reason: {err}"
            assert match["target"] == describe_pose(pos, rot) == err.target
            assert err.primitive == "move(grid)"
            # A miss must really miss: the residual it reports exceeds a tolerance.
            assert float(match["mm"]) > POSITION_TOLERANCE * 1e3 or float(match["deg"]) > 1.0, str(err)
            reasons[re.sub(r"[\d.]+", "#", match["reason"])] += 1
            continue
        assert not robot.limits.violations(q), f"{describe_pose(pos, rot)}: solution outside the limits"
        p, r = kin.tcp_pose(q)
        assert np.linalg.norm(p - pos) <= POSITION_TOLERANCE
        assert np.arccos(np.clip((np.trace(r.T @ rot) - 1) / 2, -1, 1)) <= ANGLE_TOLERANCE
        hits += 1
    fraction = hits / len(targets)
    summary = f"IK coverage: {hits}/{len(targets)} = {100 * fraction:.1f}% of top-grasp poses (1 mm, 1 deg)"
    misses = "".join(f"\n  {n} misses: {reason}" for reason, n in reasons.most_common())
    return fraction, summary + misses


def _record(request: pytest.FixtureRequest, fraction: float, summary: str) -> None:
    """Keeps the figure with the test's report. (Not the record_property fixture: under --junitxml's default
    xunit2 family it warns, and warnings are errors here.)"""
    request.node.user_properties += [("ik_coverage", round(fraction, 4)), ("ik_coverage_summary", summary)]


def test_ik_reaches_95_percent_of_the_top_grasp_workspace(
    robot: Robot, ik: IK, request: pytest.FixtureRequest
) -> None:
    targets = _grid(robot, nx=7, ny=8, nz=5, yaws=(0.0, np.pi / 2))
    fraction, summary = _coverage(robot, ik, targets)
    _record(request, fraction, summary)
    assert fraction >= 0.95, summary


@pytest.mark.slow
def test_ik_reaches_95_percent_of_a_dense_top_grasp_grid(
    robot: Robot, ik: IK, request: pytest.FixtureRequest
) -> None:
    targets = _grid(robot, nx=13, ny=15, nz=10, yaws=(-np.pi / 2, -np.pi / 4, 0.0, np.pi / 4, np.pi / 2))
    fraction, summary = _coverage(robot, ik, targets)
    _record(request, fraction, summary)
    assert fraction >= 0.95, summary


def test_a_target_2_m_away_names_target_and_residual(ik: IK) -> None:
    pos = np.array([2.0, 0.0, 0.3])
    with pytest.raises(PrimitiveError) as caught:
        ik.solve(pos, tcp_down(), label="move(far)")
    message = str(caught.value)
    assert message.startswith("move(far): cannot reach TCP (2.000, 0.000, 0.300) m")
    match = MISS.search(message)
    assert match and float(match["mm"]) > 1000, message
    assert "stretched, the arm reaches 0.790 m" in match["reason"]


def test_a_target_at_the_base_blames_the_elbow(ik: IK) -> None:
    with pytest.raises(PrimitiveError, match=r"misses by .* mm .*the elbow joint_a3 \(limit 120 deg\) folds"):
        ik.solve(np.array([0.15, 0.0, 0.1]), tcp_down())


def test_a_pose_past_the_wrist_limit_names_the_joints(ik: IK) -> None:
    # Pointing up with the wrist below the table: the forearm points about 140 deg from up, so joint_a5 would
    # have to bend 140 deg back (limit 120); the shoulder-wrist distance itself is feasible.
    pos, rot = np.array([0.5, 0.0, 0.1]), np.eye(3)
    assert ik.why_unreachable(pos, rot) is None
    with pytest.raises(PrimitiveError, match=r"misses by .* \(joint limits: .*joint_a5 at 120 deg\)$"):
        ik.solve(pos, rot)


def test_a_target_behind_the_base_is_reached_over_the_shoulder(robot: Robot, ik: IK) -> None:
    # From home the QP would stall against the limits; the restart from a turned or mirrored home finds it.
    pos, rot = np.array([-0.5, 0.0, 0.1]), tcp_down()
    q = ik.solve(pos, rot)
    p, _ = robot.kinematics.tcp_pose(q)
    assert np.linalg.norm(p - pos) <= POSITION_TOLERANCE


def test_ik_step_respects_velocity_limits_and_converges(robot: Robot, ik: IK) -> None:
    pos, rot = np.array([0.5, 0.2, 0.1]), tcp_down(0.3)
    dt = CONTROL_PERIOD  # the runtime's tick: IK steps once per control period
    q = robot.home.copy()
    for _ in range(round(3.0 / dt)):  # 3 s of ticks
        q_next = ik.step(q, pos, rot, dt)
        assert np.all(np.abs(q_next - q) <= robot.limits.velocity * dt * (1 + 1e-6))
        assert not robot.limits.violations(q_next)
        q = q_next
    dp, da = ik.residual(q, pos, rot)
    assert dp < 1e-4 and da < np.radians(0.01)


def test_ik_step_from_outside_the_limits_is_a_primitive_error(robot: Robot, ik: IK) -> None:
    q = robot.home.copy()
    q[1] = np.radians(130)
    with pytest.raises(PrimitiveError, match=r"no IK step toward TCP \("):
        ik.step(q, np.array([0.5, 0.0, 0.1]), tcp_down(), CONTROL_PERIOD)


def test_a_start_outside_the_limits_still_gives_a_solution_inside(robot: Robot, ik: IK) -> None:
    q = robot.home.copy()
    q[3] = np.radians(125)  # joint_a3 limit 120 deg: q_init is only a seed
    solution = ik.solve(np.array([0.5, 0.0, 0.1]), tcp_down(), q_init=q)
    assert not robot.limits.violations(solution)
