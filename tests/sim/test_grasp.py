"""The gripper holds a box by friction alone: approach, close, lift 20 cm, hold 2 s, open.

No weld and no teleport: the box is a free body added with MjSpec, the arm moves only through IK references
fed to the joint-impedance controller, and the box rises only because the pads squeeze it.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import mujoco
import numpy as np
import pytest

from secrun.sim import IK, Controller, Robot, scene_spec, tcp_down
from secrun.sim.assembly import compile_model
from secrun.sim.robot import TABLE_TOP_Z
from secrun.spec.robot import HOME_KEY, RobotDescription, load_robot, robot_names

ROBOT_NAMES = robot_names()
BOX_SIZE, BOX_MASS = 0.05, 0.3  # [m], [kg]
BOX_XY = np.array([0.55, 0.0])
#: TCP this far above the table when closing: the pads span the box's middle, fingertips clear the table.
GRASP_HEIGHT = 0.03
LIFT = 0.20
HOLD = 2.0
MAX_SLIP = 3e-3
MIN_TOUCH = 1.0  # [N]


@dataclass
class GraspRun:
    """What one pick-lift-hold-open sequence measured."""

    touch_before_close: tuple[float, float] = (0.0, 0.0)
    lift_height: float = 0.0
    hold_slip: float = 0.0
    hold_min_touch: float = np.inf
    hold_box_contacts: set[str] = field(default_factory=set)
    touch_after_open: tuple[float, float] = (np.nan, np.nan)
    warnings: int = 0


class Cell:
    """The robot in a scene with a free 5 cm box on the table in front of it."""

    def __init__(self, description: RobotDescription, pad_friction: float | None = None) -> None:
        spec = scene_spec(robot=description)
        hand = description.gripper
        body = spec.worldbody.add_body(name="box", pos=[*BOX_XY, TABLE_TOP_Z + BOX_SIZE / 2])
        body.add_freejoint()
        body.add_geom(
            name="box",
            type=mujoco.mjtGeom.mjGEOM_BOX,
            size=[BOX_SIZE / 2] * 3,
            mass=BOX_MASS,
            rgba=[0.8, 0.2, 0.2, 1],
        )
        self.model = compile_model(spec)
        if pad_friction is not None:
            for pad in (hand.left.geom, hand.right.geom):
                self.model.geom(pad).friction[0] = pad_friction
        self.data = mujoco.MjData(self.model)
        mujoco.mj_resetDataKeyframe(self.model, self.data, self.model.key(HOME_KEY).id)
        mujoco.mj_forward(self.model, self.data)
        self.robot = Robot(self.model, description)
        self.ik = IK(self.robot)
        self.controller = Controller(self.robot, self.data)
        self.box = self.model.body("box").id
        self.rot = tcp_down(description.arm.home_yaw)
        # The pads' lower ends this far above the table when they close (the hand's own geometry).
        self.grasp_height = max(GRASP_HEIGHT, hand.pad_below_tcp + 0.01)

    def move(self, target: np.ndarray, duration: float) -> None:
        """Moves the TCP on a straight, minimum-jerk line to ``target``, one IK step per control tick."""
        ctl = self.controller
        start, _ = self.ik.tcp_pose(ctl.q_ref)
        ticks = max(1, round(duration / ctl.control_period))
        for i in range(1, ticks + 1):
            s = i / ticks
            s = s**3 * (10 - 15 * s + 6 * s**2)
            ctl.set_reference(
                self.ik.step(ctl.q_ref, start + s * (target - start), self.rot, ctl.control_period)
            )
            ctl.tick()

    def box_in_tcp(self) -> np.ndarray:
        """The box centre in the TCP frame [m]."""
        tcp = self.robot.tcp_site
        return self.data.site_xmat[tcp].reshape(3, 3).T @ (
            self.data.xpos[self.box] - self.data.site_xpos[tcp]
        )

    def box_contacts(self) -> set[str]:
        """Names of the geoms touching the box now."""
        geoms = self.data.contact.geom[: self.data.ncon]
        touching = geoms[(self.model.geom_bodyid[geoms] == self.box).any(axis=1)]
        return {self.model.geom(g).name for g in touching.ravel() if self.model.geom_bodyid[g] != self.box}

    def pick_lift_hold_open(self) -> GraspRun:
        run = GraspRun()
        ctl, robot = self.controller, self.robot
        above = np.array([*BOX_XY, TABLE_TOP_Z + 0.12])
        ctl.set_gripper(self.robot.max_opening * 0.9)
        self.move(above, 1.0)
        self.move(np.array([*BOX_XY, TABLE_TOP_Z + self.grasp_height]), 1.0)
        ctl.run(0.2)
        run.touch_before_close = robot.touch(self.data)
        ctl.set_gripper(0.0)
        ctl.run(0.5)
        z_grasped = self.data.xpos[self.box][2]
        # Ramped, not stepped: a step lift slips on the box's inertia.
        self.move(above + [0.0, 0.0, LIFT - 0.12 + self.grasp_height], 2.0)
        ctl.run(0.2)
        run.lift_height = float(self.data.xpos[self.box][2] - z_grasped)
        start = self.box_in_tcp()
        for _ in range(round(HOLD / ctl.control_period)):
            ctl.update()
            for _ in range(ctl.steps_per_tick):  # the pads must press at every physics step, not every tick
                ctl.step(1)
                run.hold_min_touch = min(run.hold_min_touch, *robot.touch(self.data))
            run.hold_slip = max(run.hold_slip, float(np.linalg.norm(self.box_in_tcp() - start)))
            run.hold_box_contacts |= self.box_contacts()
        ctl.set_gripper(self.robot.max_opening * 0.9)
        ctl.run(0.5)
        run.touch_after_open = robot.touch(self.data)
        run.warnings = sum(w.number for w in self.data.warning)
        return run


@pytest.mark.parametrize("name", ROBOT_NAMES)
def test_gripper_lifts_and_holds_a_box_by_friction(name: str) -> None:
    description = load_robot(name)
    cell = Cell(description)
    hand = description.gripper
    # Friction alone: the only equality is the finger coupling, a joint constraint; nothing welds the box.
    assert [cell.model.eq(i).type for i in range(cell.model.neq)] == [mujoco.mjtEq.mjEQ_JOINT]
    run = cell.pick_lift_hold_open()
    measured = (
        f"lifted {run.lift_height * 1e3:.1f} mm; {HOLD} s hold: slip {run.hold_slip * 1e3:.2f} mm, "
        f"weakest pad {run.hold_min_touch:.1f} N; after opening {run.touch_after_open} N"
    )
    assert run.touch_before_close == (0.0, 0.0), "the open pads touched the box before closing"
    assert run.lift_height == pytest.approx(LIFT, abs=0.01), measured
    assert run.hold_slip < MAX_SLIP, measured
    assert run.hold_min_touch > MIN_TOUCH, measured
    pads = {hand.left.geom, hand.right.geom}
    assert run.hold_box_contacts == pads, "something besides the pads holds the box"
    assert run.touch_after_open == (0.0, 0.0), measured
    assert run.warnings == 0


def test_slippery_pads_drop_the_box() -> None:
    # The control, on the tactile gripper: at pad friction 0.03 the squeeze (2 pads x 30 N x 0.03 = 1.8 N)
    # cannot carry 2.9 N.
    run = Cell(load_robot("kuka_lwr4"), pad_friction=0.03).pick_lift_hold_open()
    assert run.lift_height < LIFT / 2
