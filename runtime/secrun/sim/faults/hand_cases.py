"""The suite's cases of the hand's own part: its drive locked where it grasps or lets go, and a grip that
gives way in the pads just after a lift (:mod:`secrun.sim.faults.suite` generates the rest).

- **The hand locked** (``stall:what=hand``) as a state begins whose outputs grasp (its tactile row N → T)
  or let go (T → N): the hand primitive that makes the change cannot close or open, and the failure names
  it as the root cause → ``postcondition`` in S_i on the hand's row, not the symptom after it (the move
  that would have lifted the cup again off the bucket it could not let go of). A retry recovers it once the
  drive is free.
- **A slip in the pads** (``slip:friction=0.1``: too little grip for the object's weight and the pull, so
  it slides down in the pads rather than out of them) just after the state before lifted the object off
  what it stood on: it comes back down onto that. What the chain then says follows from the rows the lift
  had changed, going back: a value the state does not allow is an unexpected change (or a constant
  violation) on that row; back onto what the state was putting it on, and every other row of the next
  column in place, it is the change made where the move was not putting it (``misplaced``); otherwise the
  hand moves on without the object and loses it (an unexpected change on the hand's row).
"""

from __future__ import annotations

from secrun.fsm import FailureKind
from secrun.sim.faults.cells import Cell, ChainView
from secrun.sim.faults.effects import diagnosis
from secrun.spec import PAIRS, RelationValue, Sensor, pair_label

T, N = RelationValue.T, RelationValue.N
#: The pads' sliding friction in a slip that keeps the object in the pads while it slides down.
SLIP_IN_PADS_FRICTION = 0.1
#: How long after the state begins the grip gives way [s]: the object is still just above what it left.
SLIP_IN_PADS_AFTER = 0.1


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


def slip_in_pads_case(chain: ChainView, state: int) -> None:
    """A slip in the pads just after a lift, in ``state`` (it holds an object the state before lifted)."""
    held = chain.held(state)
    if held is None or state == 0:
        return
    machine = chain.machine
    lifted = {
        r: chain.col(state - 1, r)
        for r, (a, b) in enumerate(PAIRS)
        if held in (a.value, b.value) and "tool" not in (a.value, b.value) and machine.mask[r]
        if chain.col(state - 1, r) is not chain.col(state, r)
    }
    if not any(v is T for v in lifted.values()):
        return  # the state before did not lift it off anything
    cell = Cell(chain, "change", state, chain.tool_row(held))
    fault = f"slip@{cell.name}:after={SLIP_IN_PADS_AFTER},friction={SLIP_IN_PADS_FRICTION}"
    back = " and ".join(f"{pair_label(r)} to {v.value}" for r, v in sorted(lifted.items()))
    why = f"the {held} slides down in the pads just after its lift, back onto what it left ({back})"
    found = diagnosis(machine, state, lifted, at_start=False)
    nxt = machine.columns[state + 1]
    landed = [r for r, v in lifted.items() if v is nxt[r] and v is T]
    completes = all(lifted.get(r, chain.col(state, r)) is nxt[r] for r in machine.watched)
    if found is not None:
        expected = cell.expects(found.kind, found.rows[0], found.rows[1:])
    elif landed and completes:
        expected = cell.expects(FailureKind.MISPLACED, landed[0], tuple(landed[1:]))
    else:
        hand_row = chain.tool_row(held)
        expected = cell.expects(chain.violation(hand_row), hand_row)
    cell.case("slip", fault, expected, why)


__all__ = ("SLIP_IN_PADS_AFTER", "SLIP_IN_PADS_FRICTION", "hand_stall_case", "slip_in_pads_case")
