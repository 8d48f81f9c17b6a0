"""``stall``: the robot stops where it is, as when its brakes engage or a drive faults.

The arm's joints (``arm``), the fingers (``hand``) or both (``robot``) are locked at their angles at onset
(joint equalities compiled in as fixtures). The controller keeps commanding; the joints do not follow, so
moves end short of their targets (a move gives up after its settle time) and a grasp closes on nothing.
A stalled hand also keeps the force it had: its drive holds the command it had at onset (its control
range is pinched to that value), as a non-backdrivable gripper does, so it neither lets go of what it holds
nor closes on what it does not. When the stall ends, the arm's reference is reset to where the arm stands.

Its cases (:mod:`.suite`), in every expected change of S_i:

- the robot locked as S_i begins: nothing it should do happens → ``postcondition`` in S_i naming the row;
- the hand alone locked (``what=hand``) as a state begins whose outputs grasp (its tactile row N → T) or
  let go (T → N): the hand primitive that makes the change cannot close or open, and the failure names it
  as the root cause → ``postcondition`` in S_i on the hand's row, not the symptom after it (the move that
  would have lifted the cup again off the bucket it could not let go of).

A retry recovers either once the drive is free.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Literal

from secrun.fsm import FailureKind
from secrun.sim.faults.cells import Cell, Change
from secrun.sim.faults.generators import CellKind, generates
from secrun.sim.faults.physical import PhysicalFault
from secrun.sim.faults.syntax import register
from secrun.spec import PAIRS, RelationValue, Sensor

N, T = RelationValue.N, RelationValue.T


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


@generates(Stall, CellKind.CHANGE, order=10)
def stall_case(cell: Cell) -> None:
    """The robot locked as the state begins: the change never happens."""
    name = cell.name
    cell.case(
        "stall",
        f"stall@{name}",
        cell.expects(FailureKind.POSTCONDITION),
        f"the robot locked as {name} begins: {Change.of(cell).words} never happens",
        recovery=f"stall@{name}:lasts=retry",
    )


@generates(Stall, CellKind.CHANGE, order=20)
def hand_stall_case(cell: Cell) -> None:
    """A locked hand where the state's hand primitive grasps or lets go of what the cell's row names."""
    chain, state, row, name = cell.chain, cell.state, cell.row, cell.name
    assert row is not None
    if not chain.hand or PAIRS[row][0].value != "tool" or chain.machine.sensors[row] is not Sensor.TACTILE:
        return
    before, after = chain.col(state, row), chain.col(state + 1, row)
    kinds = [p.kind for p in chain.machine.outputs[state]]
    part = "grasp" if (before, after) == (N, T) else "ungrasp" if (before, after) == (T, N) else None
    if part is None or part not in kinds:
        return
    verb = "close on" if part == "grasp" else "let go of"
    fault = f"stall@{name}:what=hand"
    cell.case(
        "stall",
        fault,
        cell.expects(FailureKind.POSTCONDITION),
        f"the hand locked as {name} begins: its {part} cannot {verb} the {PAIRS[row][1].value}",
        recovery=f"{fault},lasts=retry",
    )


__all__ = ("Stall", "hand_stall_case", "stall_case")
