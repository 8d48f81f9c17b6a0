"""``stall``: the robot stops where it is, as when its brakes engage or a drive faults.

The arm's joints (``arm``), the fingers (``hand``) or both (``robot``) are locked at their angles at onset
(joint equalities compiled in as fixtures). The controller keeps commanding; the joints do not follow, so
moves end short of their targets (a move gives up after its settle time) and a grasp closes on nothing.
A stalled hand also keeps the force it had: its drive holds the command it had at onset (its control
range is pinched to that value), as a non-backdrivable gripper does, so it neither lets go of what it holds
nor closes on what it does not. When the stall ends, the arm's reference is reset to where the arm stands.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Literal

from secrun.sim.faults.physical import PhysicalFault
from secrun.sim.faults.syntax import register


@register
@dataclass(kw_only=True)
class Stall(PhysicalFault):
    """Locked joints."""

    name = "stall"
    summary = "the arm, the hand or the whole robot locked where it is (brakes on, a drive fault)"

    what: Literal["robot", "arm", "hand"] = field(default="robot", metadata={"doc": "what stops"})

    @property
    def joints(self) -> tuple[str, ...]:
        """The joints it locks: the arm's, the left finger (the right one is coupled to it), or both."""
        robot = self.world.built.robot.description
        arm, hand = robot.arm.joints, robot.gripper.fingers[:1]
        return {"arm": arm, "hand": hand, "robot": (*arm, *hand)}[self.what]

    def apply(self) -> str:
        self.fixtures.lock(self.joints)
        if self.what != "arm":
            gripper = self.world.built.robot.gripper_ctrl
            self._range = (gripper, self.model.actuator_ctrlrange[gripper].copy())
            self.model.actuator_ctrlrange[gripper] = self.data.ctrl[gripper]
        n = len(self.world.built.robot.joint_names)
        return {"arm": f"the arm's {n} joints", "hand": "the fingers", "robot": "the arm and the fingers"}[
            self.what
        ] + " locked"

    def clear(self) -> None:
        self.fixtures.unlock(self.joints)
        if self.what != "arm":
            gripper, ctrlrange = self._range
            self.model.actuator_ctrlrange[gripper] = ctrlrange
        if self.what != "hand":
            # Resuming, the controller takes up from where the arm is, as a real drive is restarted after a
            # stop: the reference it kept moving meanwhile would otherwise pull the arm there at full torque.
            # A primitive still running when the stall ends (``lasts`` in seconds) keeps its own reference.
            robot = self.world.built.robot
            self.world.controller.set_reference(robot.q(self.data), label="stall")


__all__ = ("Stall",)
