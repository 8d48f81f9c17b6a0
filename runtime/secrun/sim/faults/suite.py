"""The failure-injection suite of an action, generated from its own matrix (not hand-picked).

Every cell of the chain is a failure hypothesis, and each gets the faults that can test it, with the
diagnosis the matrix predicts (kind, state, relation):

- **every constant cell** (row r constant, state i) × ``knock`` and ``remove``: the object of the pair is
  knocked off what it rests on (or into what it must not touch), or taken out of the scene, halfway
  through the state → ``constant_violation`` in S_i on r;
- **every expected change** (row r changes from column i to i+1) × ``block``, ``displace``, ``slip``,
  ``stall``:

  - ``stall`` (the robot locked as it enters S_i): nothing it should do happens → ``postcondition`` in S_i
    naming r;
  - ``displace`` (an arrival: the tool reaches X, or the carried object arrives on Y; or a cover's
    hiding): what is approached (or what would be hidden) moves out of the way as the approach that makes
    the change begins → ``postcondition`` in S_i naming r; unless the shift itself breaks a relation the
    chain watches (the object moved off something that stays, out of a fixed box): then what it breaks,
    as the nominal run's scene at that moment says (:mod:`.effects`);
  - ``block``: for an arrival, an obstacle between the mover and what it approaches, at the same moment
    → ``postcondition`` in S_i naming r; for a departure of the held object (lifted off its support), the
    object pinned: the hand lifts without it and loses it → ``unexpected_change`` in S_i on the hand's row;
  - ``slip`` (an object held through S_i): its grip gives way when it is carried highest (or as it is
    about to be lifted) and the hand loses it → ``unexpected_change`` in S_i on the hand's row;
  - the hand alone locked where S_i grasps or lets go, and a slip in the pads just after a lift
    (:mod:`.hand_cases`): the grasp or ungrasp named as the root cause; the object back on what it left,
    diagnosed from the rows the lift had changed (``misplaced`` where that completes the next column);

- **each watched row** × the sensor faults: ``stuck`` as S_i begins, in every state where the row should
  change → ``postcondition`` in S_i on it; ``delay`` as long as the state's timeout (later than anything
  its outputs and the settle window can take; a delay within the settle window is tolerated, as the fault
  tests show), likewise; ``flicker`` (90 % wrong samples) in every state where the row should hold →
  ``constant_violation`` or ``unexpected_change`` in S_i on it;
- **each state whose moves go to a role's object** × ``unreachable``: that object moved out of reach as the
  state begins → ``primitive`` failure in S_i, found before any motion; unless the move breaks a
  relation the chain watches (as ``displace``): then that, which in S1, moved before the precondition is
  checked, is a ``precondition`` failure.

A case no sensor of the chain can see is listed as *undetectable* with its reason (a fault on a
``dont_care`` row; a constant row stuck at its only value) and run to check it raises no alarm; a case a
fault cannot make is listed as *inapplicable* with its reason (the place cannot be moved; a state too
short for a fault to land in it) and not run. Timing comes from a nominal run (:mod:`.profile`).
"""

from __future__ import annotations

import math

from secrun.fsm import FailureKind, Machine
from secrun.sim.faults.cells import (
    MIN_STATE,
    Case,
    Cell,
    ChainView,
    Change,
    Expected,
    Status,
    constant_target,
    shift_case,
)
from secrun.sim.faults.hand_cases import hand_stall_case, slip_in_pads_case
from secrun.sim.faults.profile import Profile
from secrun.spec import PAIRS, Action, Move, RelationValue, Role, Sensor, pair_label

N, T, A = RelationValue.N, RelationValue.T, RelationValue.A
#: A state must last this long for a flicker from its start to pass the debounce within it [s].
MIN_FLICKER_STATE = 0.3
#: The share of wrong samples a detectable flicker has.
FLICKER_P = 0.9
#: A slip of an object about to leave its support comes this long after the state begins [s].
SLIP_EARLY = 0.1


def _constant_cases(cell: Cell) -> None:
    chain, row, name = cell.chain, cell.row, cell.name
    assert row is not None
    pair = constant_target(cell, "knock")
    if pair is None:
        constant_target(cell, "remove")  # skipped likewise, with the same reason
        return
    value, a, b, objects, target, other, after = (
        pair.value,
        pair.a,
        pair.b,
        pair.objects,
        pair.target,
        pair.other,
        pair.after,
    )
    expected = cell.expects(FailureKind.CONSTANT_VIOLATION)

    contents = [r for r in (a, b) if chain.profile.kinds.get(r) == "content"]
    pressed = [r for r in objects if chain.pressed(cell.state, r)]
    if contents:
        cell.skip(
            "knock", f"the {contents[0]} moves with its container: no knock separates them (remove covers it)"
        )
    elif pressed:
        cell.skip(
            "knock", f"in {name} the tool presses the {pressed[0]} down: no knock lifts it (remove covers it)"
        )
    elif value is T:
        cell.case(
            "knock",
            f"knock@{name}:role={target},direction=up,after={after}",
            expected,
            f"the {target} knocked up off the {other}",
        )
    elif value is N and other not in ("tool", "place"):
        cell.case(
            "knock",
            f"knock@{name}:role={target},direction=toward,toward={other},after={after}",
            expected,
            f"the {target} knocked into the {other}",
        )
    else:
        cell.skip("knock", f"{pair_label(row)} is constant {value.value}: no knock makes it change reliably")

    if value is A or (value is N and chain.machine.sensors[row] is not Sensor.VISION):
        cell.skip("remove", f"{pair_label(row)} reads {value.value} with the {target} gone too")
    else:
        cell.case(
            "remove",
            f"remove@{name}:role={target},after={after}",
            expected,
            f"the {target} taken out of the scene",
        )


def _hidden_here(chain: ChainView, state: int, held: str | None) -> list[str]:
    """The objects that become hidden (A) in the transition out of ``state``, but the one held."""
    out = []
    for r, pair in enumerate(PAIRS):
        if chain.col(state + 1, r) is A and chain.col(state, r) is not A:
            out += [p.value for p in pair if p.value not in ("tool", "place", held) and p.value not in out]
    return out


def _change_cases(cell: Cell) -> None:
    chain, state, row, name = cell.chain, cell.state, cell.row, cell.name
    assert row is not None
    outputs = chain.machine.outputs[state]
    c = Change.of(cell)
    before, a, b, held, approach = c.before, c.a, c.b, c.held, c.approach
    mover, target, change, arrival, hiding = c.mover, c.target, c.words, c.arrival, c.hiding
    post = cell.expects(FailureKind.POSTCONDITION)

    cell.case(
        "stall",
        f"stall@{name}",
        post,
        f"the robot locked as {name} begins: {change} never happens",
        recovery=f"stall@{name}:lasts=retry",
    )
    hand_stall_case(cell)

    # displace: what is approached (or what would be hidden) moves out of the way.
    hidden = next((r for r in (a, b) if r not in (held, "place", "tool")), None) if hiding else None
    if approach is None:
        cell.skip("displace", f"{name} has no motion to displace anything before")
    elif arrival and target not in (None, "place") and chain.movable(target):
        fault = f"displace@{name}:role={target},at={approach}"
        why = f"the {target} moved out of the way as {outputs[approach].label} begins"
        shift_case(cell, "displace", fault, target, approach, post, why, recovery=fault)
    elif hiding and held is not None and hidden is not None and chain.movable(hidden):
        fault = f"displace@{name}:role={hidden},at={approach}"
        why = f"the {hidden} moved from under the {held} as it comes down"
        shift_case(cell, "displace", fault, hidden, approach, post, why, recovery=fault)
    elif hiding:
        cell.skip("displace", f"{change}: nothing here can be moved out of hiding")
    elif arrival and target == "place":
        cell.skip("displace", f"{change}: the place cannot be moved")
    else:
        cell.skip("displace", f"{change} is a separation: it needs nothing to be where it is")

    # block: an obstacle in the way of an arrival; a pin on a held object that must leave its support.
    covered = _hidden_here(chain, state, held)
    if arrival and target == "place" and held is not None and covered:
        target = covered[0]  # a cover set down over an object: the obstacle goes on that object
    if arrival and target is not None and approach is not None:
        fault = f"block@{name}:role={target},at={approach}"
        cell.case(
            "block",
            fault,
            post,
            f"an obstacle between the {mover} and the {target}",
            recovery=f"{fault},lasts=retry",
        )
    elif hiding:
        cell.skip(
            "block",
            f"{change} follows the cover's arrival, which its own block stops; a cover stopped "
            "above the object may hide it all the same",
        )
    elif a == "tool":
        cell.skip(
            "block",
            f"{change}: the tool separates by its own motion: nothing in the way or pinned keeps "
            "them in touch (see stall)",
        )
    elif held in (a, b) and before in (T, A):
        hand_row = chain.tool_row(held)
        cell.case(
            "block",
            f"block@{name}:role={held},how=pin",
            cell.expects(chain.violation(hand_row), hand_row),
            f"the {held} pinned where it stands: the hand moves on and loses it",
        )
    else:
        cell.skip("block", f"{change}: nothing moves that could be blocked")

    # slip: the held object's grip gives way, before it is lifted or where it is carried highest.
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


def _reach_case(cell: Cell) -> None:
    chain, name = cell.chain, cell.name
    for primitive in chain.machine.outputs[cell.state]:
        if not isinstance(primitive, Move):
            continue
        target = primitive.to
        position = chain.action.positions.get(target) if isinstance(target, str) else target
        if position is None:
            continue
        role = position.anchor.value
        if role not in ("obj1", "obj2") or not chain.movable(role):
            continue
        if chain.col(cell.state, chain.tool_row(role)) is T:
            continue  # held or pushed: moving it away is not making a target unreachable
        why = f"the {role} moved out of reach as {name} begins: {primitive.label} cannot be planned"
        fault = f"unreachable@{name}:role={role}"
        shift_case(cell, "unreachable", fault, role, None, cell.expects(FailureKind.PRIMITIVE), why)
        return


def _sensor_cases(chain: ChainView, row: int) -> None:
    m = chain.machine
    label = pair_label(row)
    a, b = (r.value for r in PAIRS[row])
    first = Cell(chain, "sensor", 0, row)
    if not m.mask[row]:
        unbound = [r for r in (a, b) if r not in chain.profile.kinds or not chain.action.roles.used(Role(r))]
        for kind, extra in (("stuck", ""), ("flicker", f",p={FLICKER_P}")):
            if unbound:
                first.skip(kind, f"{label}: {' and '.join(unbound)} unused or unbound: nothing to sense")
            else:
                first.unseen(
                    kind,
                    f"{kind}:row=R{row + 1}{extra}",
                    f"{label} is dont_care: the chain does not watch it",
                )
        return
    changing, steady = chain.changing(row), chain.steady(row)
    if not changing:
        for kind in ("stuck", "delay"):
            first.unseen(
                kind,
                f"{kind}:row=R{row + 1}",
                f"{label} never changes: held or late, it reads what the chain expects",
            )
    for i in changing:
        cell = Cell(chain, "sensor", i, row)
        post = cell.expects(FailureKind.POSTCONDITION)
        cell.case(
            "stuck",
            f"stuck@{cell.name}:row=R{row + 1}",
            post,
            f"{label} held at {chain.col(i, row).value} from {cell.name} on",
        )
        ticks = math.ceil(m.timeouts[i] / chain.profile.dt)
        cell.case(
            "delay",
            f"delay@{cell.name}:row=R{row + 1},ticks={ticks}",
            post,
            f"{label} read {ticks} samples late (the state's timeout): later than its outputs and the "
            "settle window can take",
        )
    for i in steady:
        cell = Cell(chain, "sensor", i, row)
        duration = chain.profile.duration(i)
        if duration < MIN_FLICKER_STATE:
            cell.skip(
                "flicker",
                f"{cell.name} lasts {duration:.2f} s here: too short for a flicker to pass the "
                "debounce in it",
            )
            continue
        # From the state's first primitive: in S1 that is once its precondition has been checked.
        cell.case(
            "flicker",
            f"flicker@{cell.name}:row=R{row + 1},p={FLICKER_P},at=0",
            cell.expects(chain.violation(row)),
            f"{label} reads {int(FLICKER_P * 100)} % wrong samples in {cell.name}",
        )


def generate(machine: Machine, action: Action, profile: Profile) -> list[Case]:
    """The suite of ``action`` (compiled to ``machine``), timed from ``profile`` (its nominal run)."""
    chain = ChainView(machine, action, profile)
    for state in range(machine.n_states):
        for row in machine.constant_rows:
            _constant_cases(Cell(chain, "constant", state, row))
        if state < machine.last:
            for row in machine.changes(state):
                _change_cases(Cell(chain, "change", state, row))
            slip_in_pads_case(chain, state)
            _reach_case(Cell(chain, "reach", state, None))
    for row in range(6):
        _sensor_cases(chain, row)
    return chain.cases


__all__ = (
    "FLICKER_P",
    "MIN_FLICKER_STATE",
    "MIN_STATE",
    "SLIP_EARLY",
    "Case",
    "Expected",
    "Status",
    "generate",
)
