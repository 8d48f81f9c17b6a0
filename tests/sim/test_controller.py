"""The joint-impedance controller holds poses under gravity, tracks reference steps and guards its limits."""

from __future__ import annotations

import mujoco
import numpy as np
import pytest

from secrun.exceptions import PrimitiveError
from secrun.sim import Controller, Robot, load_scene

#: A reference step settles to within this of the reference [rad] ...
SETTLE_TOLERANCE = 1e-3
#: ... within this time after the step [s], and stays there.
SETTLE_TIME = 1.0
#: The step: every joint at once [rad] (large enough to saturate A1, A2 against their torque limits).
STEP = 0.1


def _start(qpos: np.ndarray | None = None) -> tuple[Robot, mujoco.MjData, Controller]:
    model, data = load_scene()
    robot = Robot(model)
    if qpos is not None:
        data.qpos[robot.qpos_adr] = qpos
        mujoco.mj_forward(model, data)
    return robot, data, Controller(robot, data)


def _no_warnings(data: mujoco.MjData) -> bool:
    return all(w.number == 0 for w in data.warning)


def test_controller_holds_home_within_1_mrad_for_2_s() -> None:
    robot, data, controller = _start()
    worst = 0.0
    for _ in range(round(2.0 / controller.control_period)):
        controller.tick()
        worst = max(worst, float(np.abs(robot.q(data) - robot.home).max()))
    assert worst < 1e-3
    assert _no_warnings(data)


def test_controller_holds_the_arm_horizontal_where_gravity_is_largest() -> None:
    # A2 = -90 deg: 42 Nm (arm) + 6 Nm (gripper) on A2 would sag 24 mrad through
    # K = 2000 without g(q).
    horizontal = np.array([0.0, -np.pi / 2, 0.0, 0.0, 0.0, 0.0, 0.0])
    robot, data, controller = _start(horizontal)
    assert robot.kinematics.gravity(robot.full_q(data))[1] > 45
    worst = 0.0
    for _ in range(round(2.0 / controller.control_period)):
        controller.tick()
        worst = max(worst, float(np.abs(robot.q(data) - horizontal).max()))
    assert worst < 1e-3
    assert _no_warnings(data) and data.ncon == 0


def test_controller_settles_a_joint_step() -> None:
    robot, data, controller = _start()
    reference = robot.home + STEP
    controller.set_reference(reference)
    settled_at = None
    for tick in range(round(2.0 / controller.control_period)):
        controller.tick()
        error = float(np.abs(robot.q(data) - reference).max())
        if error > SETTLE_TOLERANCE:
            settled_at = None
        elif settled_at is None:
            settled_at = (tick + 1) * controller.control_period
    settling = f"{STEP} rad step on all joints: within {SETTLE_TOLERANCE * 1e3:.0f} mrad after {settled_at} s"
    assert settled_at is not None and settled_at <= SETTLE_TIME, settling
    # No steady-state error: the gravity feed-forward is exact at rest.
    assert error < 1e-5
    assert _no_warnings(data)


def test_torques_stay_within_the_limits_during_a_step() -> None:
    robot, data, controller = _start()
    controller.set_reference(robot.home + STEP)
    saturated = np.zeros(7, dtype=bool)
    for _ in range(500):
        controller.update()
        controller.step(1)  # actuator_force is the torque applied during that physics step
        torque = np.abs(controller.torque())
        assert np.all(torque <= robot.limits.torque + 1e-9)
        saturated |= torque >= robot.limits.torque - 1e-9
    assert saturated[:2].all(), "a 0.1 rad step asks A1, A2 for 200 Nm; the 176 Nm limit must clip it"


@pytest.mark.parametrize("joint", range(7))
def test_a_reference_outside_the_limits_is_a_primitive_error(joint: int) -> None:
    robot, _, controller = _start()
    reference = robot.home.copy()
    reference[joint] = robot.limits.upper[joint] + 0.01
    with pytest.raises(
        PrimitiveError, match=rf"^move\(far\): joint reference outside .*{robot.joint_names[joint]}"
    ):
        controller.set_reference(reference, label="move(far)")
    np.testing.assert_array_equal(controller.q_ref, robot.home)


def test_gripper_opening_is_clipped_to_the_stroke() -> None:
    robot, data, controller = _start()
    controller.set_gripper(0.5)
    assert data.ctrl[robot.gripper_ctrl] == pytest.approx(0.10)
    controller.set_gripper(-1.0)
    assert data.ctrl[robot.gripper_ctrl] == 0.0
