"""The monitor on its own: debouncing raw samples, and which values are failures in which state."""

from __future__ import annotations

import pytest

from secrun.exceptions import SecrunError
from secrun.fsm import FailureKind, Monitor, compile_file
from secrun.spec import RelationValue, Sensor
from secrun.testing import column_with, relations
from tests.support.data import REPO

N, T, A = RelationValue.N, RelationValue.T, RelationValue.A
PUT_ON = compile_file(REPO / "actions" / "put_on.yaml")


def test_a_value_counts_after_k_consecutive_samples() -> None:
    monitor = Monitor(PUT_ON)
    k = PUT_ON.debounce
    start = PUT_ON.columns[0]
    for _ in range(k - 1):
        assert monitor.observe(start) == ()
        assert not monitor.ready
    assert monitor.observe(start) == (0, 1, 2, 3, 4, 5)
    assert monitor.ready and monitor.values == start
    grasped = column_with(start, {0: T})
    for _ in range(k - 1):
        assert monitor.observe(grasped) == ()
    assert monitor.observe(grasped) == (0,)
    assert monitor.values[0] is T


def test_an_interrupted_run_of_samples_starts_counting_again() -> None:
    monitor = Monitor(PUT_ON)
    k = PUT_ON.debounce
    start = PUT_ON.columns[0]
    for _ in range(k):
        monitor.observe(start)
    grasped = column_with(start, {0: T})
    for _ in range(k - 1):
        monitor.observe(grasped)
    monitor.observe(start)  # one sample back: the count of T starts over
    for _ in range(k - 1):
        assert monitor.observe(grasped) == ()
    assert monitor.observe(grasped) == (0,)


@pytest.mark.parametrize("spelling", ["N N N N T T", "NNNNTT", ["N", "N", "N", "N", "T", "T"]])
def test_relations_accept_every_spelling(spelling: object) -> None:
    assert relations(spelling) == (N, N, N, N, T, T)


def test_violations_depend_on_the_state() -> None:
    monitor = Monitor(PUT_ON, names={"obj1": "the cup"})
    # In S2 the cup is held and on the table; its leaving the table (column S3) is allowed.
    lifted = PUT_ON.columns[2]
    for _ in range(PUT_ON.debounce):
        monitor.observe(lifted)
    assert monitor.violation(1, 0.0, None) is None
    # The same values in S1 are an unexpected change: R5 may not leave the table before the grasp.
    failure = monitor.violation(0, 1.5, "grasp")
    assert failure.kind is FailureKind.UNEXPECTED_CHANGE and failure.state == "S1" and failure.index == 0
    # Only R5 is at fault: R1 going T is the transition S1 -> S2 under way, which the chain allows.
    [mismatch] = failure.mismatches
    assert (mismatch.row, mismatch.label, mismatch.roles) == (4, "R5 r(obj1,place)", ("obj1", "place"))
    assert mismatch.expected == (T,) and mismatch.observed is N and mismatch.sensor is Sensor.VISION
    # The sentence names the state, the running primitive, the relation and its sensor, and the object by
    # the name the monitor was given.
    assert failure.sentence.startswith("In S1, while grasp ran, R5 r(obj1,place) became N (vision)")
    assert "the chain expects T" in failure.sentence and "the cup" in failure.sentence
    # The bucket off the table is a constant violation anywhere, and says so whatever runs.
    for _ in range(PUT_ON.debounce):
        monitor.observe(column_with(lifted, {5: N}))
    for state in range(PUT_ON.n_states):
        constant = monitor.violation(state, 0.0, None)
        assert constant.kind is FailureKind.CONSTANT_VIOLATION and constant.state == PUT_ON.states[state]
        assert [(m.row, m.expected, m.observed) for m in constant.mismatches] == [(5, (T,), N)]
        assert constant.sentence.startswith(f"In {PUT_ON.states[state]}, R6 r(obj2,place) became N (vision)")
        assert "must stay T" in constant.sentence and "while" not in constant.sentence


def test_plain_letters_from_a_world_are_read_as_relations_and_junk_is_refused() -> None:
    monitor = Monitor(PUT_ON)
    letters = tuple(v.value for v in PUT_ON.columns[0])
    for _ in range(PUT_ON.debounce):
        monitor.observe(letters)
    assert monitor.values == PUT_ON.columns[0]
    assert all(type(v) is RelationValue for v in monitor.values)
    with pytest.raises(SecrunError, match=r"sensed 'X' for R1 r\(tool,obj1\); a relation is one of N, T, A"):
        monitor.observe(("X", *letters[1:]))
