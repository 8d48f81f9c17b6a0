"""``slip``: the held object's grip gives way (wet or greasy), and it slides out of the hand.

The pads' friction drops to ``friction`` (the pads' friction governs a grasp: they have contact priority),
and a downward ``pull`` acts on the held object while the fault lasts (someone tugs at it, or it is
heavier than it looks). Pad friction and the pull are restored when the fault ends. A hand that holds
nothing at onset (or not the object ``role`` names) has no grip to give way: the fault cannot be made
then, and the run stops saying so.

Its cases (:mod:`.suite`):

- in every expected change of a state that holds an object through it: its grip gives way where it is
  carried highest (or as it is about to be lifted off its support) and the hand loses it →
  ``unexpected_change`` in S_i on the hand's row;
- in a state holding an object the state before lifted, a slip in the pads (``friction=0.1``: too little
  grip for the object's weight and the pull, so it slides down in the pads rather than out of them) just
  after the lift: it comes back down onto what it left. What the chain then says follows from the rows the
  lift had changed, going back: a value the state does not allow is an unexpected change (or a constant
  violation) on that row; back onto what the state was putting it on, and every other row of the next
  column in place, it is the change made where the move was not putting it (``misplaced``); otherwise the
  hand moves on without the object and loses it (an unexpected change on the hand's row).
"""

from __future__ import annotations

from dataclasses import dataclass, field

from secrun.exceptions import FaultError
from secrun.fsm import FailureKind
from secrun.sim.faults.base import CannotApply
from secrun.sim.faults.cells import Cell
from secrun.sim.faults.effects import diagnosis
from secrun.sim.faults.generators import CellKind, generates
from secrun.sim.faults.physical import PhysicalFault
from secrun.sim.faults.syntax import register
from secrun.sim.objects import SceneObject
from secrun.spec import PAIRS, RelationValue, Role, pair_label

T = RelationValue.T
#: A slip of an object about to leave its support comes this long after the state begins [s].
SLIP_EARLY = 0.1
#: The pads' sliding friction in a slip that keeps the object in the pads while it slides down.
SLIP_IN_PADS_FRICTION = 0.1
#: How long after the state begins a slip in the pads comes [s]: the object is still just above what it left.
SLIP_IN_PADS_AFTER = 0.1


@register
@dataclass(kw_only=True)
class Slip(PhysicalFault):
    """A grasp that no longer holds."""

    name = "slip"
    summary = "the held object's grip gives way: pad friction drops and a pull drags the object down"

    role: Role | None = field(default=None, metadata={"doc": "the object (default: whatever the hand holds)"})
    friction: float = field(default=0.05, metadata={"doc": "the pads' sliding friction while it lasts"})
    pull: float = field(default=5.0, metadata={"doc": "a downward pull on the object [N]"})

    def check(self) -> None:
        if self.friction < 0 or self.pull < 0:
            raise FaultError(f"fault {self.label!r}: friction and pull must be >= 0")

    def bind_targets(self) -> None:
        if self.role is not None:
            self.object(self.role)
        self._pads = self.world.built.robot.pad_geoms
        self._saved = self.model.geom_friction[self._pads, 0].copy()
        self._obj: SceneObject | None = None

    def apply(self) -> str:
        held = self.held()
        if self.role is not None and held is not self.object(self.role):
            holds = f"it holds the {held.name}" if held is not None else "it holds nothing"
            raise CannotApply(f"the hand does not hold the {self.object(self.role).name} at onset ({holds})")
        if held is None:
            raise CannotApply("the hand holds nothing at onset: there is no grip to give way")
        self._obj = held
        self.model.geom_friction[self._pads, 0] = self.friction
        self.tick()
        return f"{self._obj.name} in the hand: pad friction {self.friction:g}, pulled by {self.pull:g} N"

    def tick(self) -> None:
        if self._obj is not None:
            self.data.xfrc_applied[self._obj.body, :3] = (0.0, 0.0, -self.pull)

    def clear(self) -> None:
        self.model.geom_friction[self._pads, 0] = self._saved
        if self._obj is not None:
            self.data.xfrc_applied[self._obj.body, :3] = 0.0


@generates(Slip, CellKind.CHANGE, order=50)
def slip_case(cell: Cell) -> None:
    """The held object's grip gives way, before it is lifted or where it is carried highest."""
    chain, state, name = cell.chain, cell.state, cell.name
    held = chain.held(state)
    if held is None:
        cell.skip("slip", f"nothing is held through {name}")
        return
    hand_row = chain.tool_row(held)
    leaving = any(
        held in (p.value, q.value)
        and "tool" not in (p.value, q.value)
        and chain.col(state, r) is T
        and chain.col(state + 1, r) is not T
        for r, (p, q) in enumerate(PAIRS)
    )
    timing = chain.profile.states.get(state)
    delay = SLIP_EARLY
    if not leaving and timing is not None and timing.peak is not None:
        delay = max(SLIP_EARLY, round(timing.peak - timing.entry, 3))
    where = "before it is lifted" if leaving else "where it is carried highest"
    cell.case(
        "slip",
        f"slip@{name}:after={delay}",
        cell.expects(chain.violation(hand_row), hand_row),
        f"the {held}'s grip gives way {where}",
    )


@generates(Slip, CellKind.STATE, order=10)
def slip_in_pads_case(state_cell: Cell) -> None:
    """A slip in the pads just after a lift, in a state holding an object the state before lifted."""
    chain, state = state_cell.chain, state_cell.state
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
    cell = state_cell.on(chain.tool_row(held))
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


__all__ = (
    "SLIP_EARLY",
    "SLIP_IN_PADS_AFTER",
    "SLIP_IN_PADS_FRICTION",
    "Slip",
    "slip_case",
    "slip_in_pads_case",
)
