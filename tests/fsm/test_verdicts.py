"""Verdicts a user can bet on: a primitive that falls short is named as the root cause, a carried object's
expected contact counts only where its move was putting it, and what was put somewhere must stay there.

The machine's side is tested with a scripted world (no physics); the judging itself in MuJoCo, on the
shipped actions, with the faults that used to end in a false success or a failure blamed on a symptom.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

import pytest

from secrun.fsm import Event, EventKind, FailureKind, Misplacement, compile_file, execute
from secrun.paths import ROOT
from secrun.runs.action import run_files
from secrun.spec import Role, Ungrasp, load_action
from secrun.testing import ScriptedWorld

ACTIONS = ROOT / "actions"
PUT_ON = ACTIONS / "put_on.yaml"
PICK_PLACE = ACTIONS / "pick_place.yaml"


# -- the machine's side, in a scripted world ---------------------------------------------------------------


def test_a_shortfall_ends_the_outputs_and_is_named_in_the_postcondition() -> None:
    machine = compile_file(PUT_ON)
    held = {3: [[(10.0, machine.columns[3])]]}  # the hand never lets go: S4's column stays
    world = ScriptedWorld.nominal(machine, scripts=held, short={"ungrasp": "could not open the hand"})
    events: list[Event] = []
    outcome = execute(machine, world, listener=events.append)
    failure = outcome.failure
    assert failure is not None and failure.kind is FailureKind.POSTCONDITION and failure.state == "S4"
    assert failure.shortfall is not None and failure.shortfall.primitive == "ungrasp"
    assert failure.sentence.startswith("In S4, ungrasp could not open the hand: R1 r(tool,obj1) stays T"), (
        failure.sentence
    )
    # S4's outputs are ungrasp, move(lifted), move(home): nothing after the ungrasp ran.
    ran = [e.data["primitive"] for e in events if e.kind is EventKind.PRIMITIVE_START and e.state == "S4"]
    assert ran == ["ungrasp"]
    (end,) = [e for e in events if e.kind is EventKind.PRIMITIVE_END and e.data["primitive"] == "ungrasp"]
    assert end.data["shortfall"] == "could not open the hand", "the trace keeps the reason"
    assert outcome.as_dict()["failure"]["shortfall"] == {
        "primitive": "ungrasp",
        "reason": "could not open the hand",
    }


def test_a_shortfall_is_retried_like_any_postcondition() -> None:
    machine = compile_file(PICK_PLACE)  # retry: 1
    held = {3: [[(10.0, machine.columns[3])]]}
    world = ScriptedWorld.nominal(machine, scripts=held, short={"ungrasp": "could not open the hand"})
    outcome = execute(machine, world)
    assert outcome.failure is not None and outcome.retries == 1
    assert [s for _, s, _ in world.starts].count(3) == 2, "S4 run twice"


def test_a_shortfall_does_not_fail_a_state_whose_change_comes_anyway() -> None:
    # The grasp "falls short", but the script still shows the next column: the change happened.
    machine = compile_file(PUT_ON)
    world = ScriptedWorld.nominal(machine, short={"grasp": "closed on nothing"})
    assert execute(machine, world).success


class _Placing(ScriptedWorld):
    """A scripted world that says where its moves take things, as the MuJoCo world does."""

    def __init__(
        self, *args: object, away: dict[int, Misplacement], at_end: Sequence[Misplacement] = (), **kw
    ):
        super().__init__(*args, **kw)  # type: ignore[arg-type]
        self.away, self.at_end, self.asked = away, tuple(at_end), []

    def judge_change(self, state, changes):  # type: ignore[no-untyped-def]
        self.asked.append((state, tuple(changes)))
        return self.away.get(state)

    def judge_end(self):  # type: ignore[no-untyped-def]
        return self.at_end


def _away(state: str, row: int | None = 4) -> Misplacement:
    return Misplacement("obj1", "move(onto_goal)", 0.224, 0.03, "onto_goal", state, row)


def _following(machine, **kw) -> _Placing:  # type: ignore[no-untyped-def]
    """A placing world that shows column i+1 once Y(i) has run (0.1 s a primitive)."""
    cols = machine.columns
    scripts = {
        i: [[(0.1 * len(machine.outputs[i]), cols[i]), (0.0, cols[i + 1])]] for i in range(machine.last)
    }
    return _Placing(scripts=scripts, initial=cols[0], **kw)


def test_a_change_made_away_from_the_move_s_target_is_misplaced() -> None:
    machine = compile_file(PICK_PLACE)
    world = _following(machine, away={2: _away("S3")}, names={"obj1": "the cup"})
    outcome = execute(machine, world)
    failure = outcome.failure
    assert failure is not None and failure.kind is FailureKind.MISPLACED and failure.state == "S3"
    assert [m.row for m in failure.mismatches] == [4], "the row whose change was misplaced"
    assert outcome.retries == 0, "a misplacement is not retried: the object is already down"
    assert "with the cup 22.4 cm from where the move was taking it" in failure.sentence, failure.sentence
    # Every transition was asked about, with the rows that change and their values.
    state, changes = world.asked[-1]
    assert state == 2 and [(r, o.value, n.value) for r, o, n in changes] == [(4, "N", "T")]


def test_an_object_no_longer_where_it_was_put_fails_at_the_end() -> None:
    machine = compile_file(PICK_PLACE)
    world = _following(machine, away={}, at_end=[_away("S3")])
    outcome = execute(machine, world)
    failure = outcome.failure
    assert failure is not None and failure.kind is FailureKind.MISPLACED and failure.state == "S5"
    assert failure.sentence.startswith(
        "When the run ended in S5, obj1 stood 22.4 cm from where move(onto_goal)"
    )
    assert failure.misplacement is not None and failure.misplacement.state == "S3"


# -- in MuJoCo --------------------------------------------------------------------------------------------


@pytest.mark.parametrize("after", [0.2, 0.5, 0.8])
def test_a_cup_that_slips_and_lands_short_of_the_goal_is_misplaced(after: float) -> None:
    result = run_files(PICK_PLACE, faults=[f"slip@S3:after={after}"])
    failure = result.outcome.failure
    assert failure is not None, f"slip after {after} s ended in success"
    assert failure.kind is FailureKind.MISPLACED and failure.state == "S3", failure.sentence
    assert [m.row for m in failure.mismatches] == [4]
    assert failure.misplacement is not None and failure.misplacement.distance > 0.05


def _release_states(path: Path) -> list[str]:
    """The states of an action whose outputs hold an ungrasp that lets go of obj1 (R1 T -> N)."""
    action = load_action(path)
    machine = compile_file(path)
    out = []
    for i in range(machine.last):
        letting_go = machine.columns[i][0].value == "T" and machine.columns[i + 1][0].value == "N"
        if letting_go and any(isinstance(p, Ungrasp) for p in action.outputs(i + 1)):
            out.append(machine.states[i])
    return out


RELEASES = [(p, s) for p in sorted(ACTIONS.glob("*.yaml")) for s in _release_states(p)]


@pytest.mark.parametrize("path,state", RELEASES, ids=[f"{p.stem}-{s}" for p, s in RELEASES])
def test_a_hand_that_cannot_open_is_named_where_the_release_should_be(path: Path, state: str) -> None:
    result = run_files(path, faults=[f"stall@{state}:what=hand"], retry=0)
    failure = result.outcome.failure
    assert failure is not None
    assert (failure.kind, failure.state) == (FailureKind.POSTCONDITION, state), failure.sentence
    assert [m.row for m in failure.mismatches] == [0]
    assert failure.sentence.startswith(f"In {state}, ungrasp could not open the hand"), failure.sentence


def test_the_release_states_are_found() -> None:
    assert ("put_on", "S4") in {(p.stem, s) for p, s in RELEASES} and len(RELEASES) >= 6


def test_a_cup_knocked_along_the_table_after_its_release_is_misplaced_at_the_end() -> None:
    result = run_files(PICK_PLACE, faults=["knock@S5:role=obj1,direction=+y,speed=2,after=0.5"])
    failure = result.outcome.failure
    assert failure is not None and failure.kind is FailureKind.MISPLACED and failure.state == "S5"
    assert failure.misplacement is not None and failure.misplacement.state == "S3"
    assert failure.sentence.startswith("When the run ended in S5, the cup stood "), failure.sentence
    assert failure.misplacement.distance > 0.1


def test_nothing_is_misplaced_in_a_nominal_run_and_the_placement_is_remembered() -> None:
    result = run_files(PICK_PLACE)
    assert result.outcome.success
    (placed,) = result.world.placements.placed.values()
    assert placed.obj.role is Role.OBJ1 and placed.state == "S3" and placed.primitive == "move(onto_goal)"


@pytest.mark.parametrize(
    "path,fault,state,primitive",
    [
        (PICK_PLACE, "stall@S1:what=hand", "S1", "open"),  # the hand locked half open at home
        (ACTIONS / "push.yaml", "stall@S1:what=hand", "S1", "close"),
        (PICK_PLACE, "stall@S3:what=arm,after=0.3", "S3", "move(above_goal)"),
    ],
    ids=["open", "close", "move"],
)
def test_a_locked_drive_is_named_by_the_primitive_it_stopped(
    path: Path, fault: str, state: str, primitive: str
) -> None:
    failure = run_files(path, faults=[fault], retry=0).outcome.failure
    assert failure is not None and failure.kind is FailureKind.POSTCONDITION and failure.state == state
    assert failure.shortfall is not None and failure.shortfall.primitive == primitive, failure.sentence
    assert failure.sentence.startswith(f"In {state}, {primitive} "), failure.sentence
