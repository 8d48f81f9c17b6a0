"""The executor and monitor on scripted worlds, generated from every action's matrix (no physics).

Each case is derived from the SEC on disk: every constant cell can break, every expected change can
stall, every variable row can take a value outside the chain, so adding an action adds its cases.
"""

from __future__ import annotations

import dataclasses
import math
import textwrap

import pytest

import secrun.testing
from secrun.fsm import EventKind, FailureKind, Machine, compile_file, execute
from secrun.spec import RelationValue
from secrun.testing import ScriptedWorld, column_with, other_value
from tests.support.data import REPO

ACTIONS = sorted((REPO / "actions").glob("*.yaml"))
MACHINES = {path.stem: compile_file(path) for path in ACTIONS}
#: Slow enough primitives that every scripted fault lands well inside the state it is meant for.
DURATION = 0.2


def _ids(cases: list[tuple]) -> list[str]:
    return ["-".join(str(part) for part in case) for case in cases]


def _world(machine: Machine, scripts: dict | None = None, **kwargs) -> ScriptedWorld:
    return ScriptedWorld.nominal(machine, scripts=scripts, durations=DURATION, **kwargs)


def _length(machine: Machine, state: int) -> float:
    return len(machine.outputs[state]) * DURATION


def _fault_in(machine: Machine, state: int, faulty: tuple[RelationValue, ...]) -> dict:
    """Scripts that show ``faulty`` halfway through ``state``.

    For the final state, the transition into it is scripted early, so that the outputs still running
    (the finish) are there to be watched when the fault comes.
    """
    cols = machine.columns
    if state < machine.last:
        return {state: [[(_length(machine, state) / 2, cols[state]), (math.inf, faulty)]]}
    before = state - 1
    return {before: [[(0.0, cols[state]), (_length(machine, before) / 2, cols[state]), (math.inf, faulty)]]}


def _cells(kind: str) -> list[tuple[str, int, int]]:
    cases = []
    for name, m in MACHINES.items():
        rows = m.constant_rows if kind == "constant" else m.variable_rows
        # A final-state fault needs outputs still running after the final transition.
        states = [s for s in range(m.n_states) if s < m.last or len(m.outputs[m.last - 1]) > 1]
        cases += [(name, s, r) for s in states for r in rows]
    return cases


def _transitions() -> list[tuple[str, int]]:
    return [(name, i) for name, m in MACHINES.items() for i in range(m.last)]


@pytest.mark.parametrize("name", list(MACHINES))
def test_nominal_run_reaches_the_last_state(name: str) -> None:
    m = MACHINES[name]
    events = []
    outcome = execute(m, _world(m), listener=events.append)
    assert outcome.success, outcome.failure
    assert outcome.failure is None
    assert outcome.visited == m.states
    assert outcome.state == m.states[-1]
    assert outcome.events == len(events)
    kinds = [e.kind for e in events]
    assert kinds[0] is EventKind.START and kinds[-1] is EventKind.END
    assert kinds.count(EventKind.TRANSITION) == m.last
    labels = [e.data["primitive"] for e in events if e.kind is EventKind.PRIMITIVE_START]
    assert labels == [p.label for outputs in m.outputs for p in outputs]


@pytest.mark.parametrize("name", list(MACHINES))
def test_replaying_the_columns_against_the_clock_succeeds(name: str) -> None:
    m = MACHINES[name]
    assert execute(m, ScriptedWorld.replay(m)).success


@pytest.mark.parametrize(("name", "state", "row"), _cells("constant"), ids=_ids(_cells("constant")))
def test_every_constant_cell_broken_is_a_constant_violation(name: str, state: int, row: int) -> None:
    m = MACHINES[name]
    broken = column_with(m.columns[state], {row: other_value(m.columns[state][row])})
    outcome = execute(m, _world(m, _fault_in(m, state, broken)))
    assert not outcome.success
    failure = outcome.failure
    assert failure.kind is FailureKind.CONSTANT_VIOLATION
    assert (failure.index, failure.state) == (state, m.states[state])
    assert [x.row for x in failure.mismatches] == [row]
    assert failure.mismatches[0].expected == (m.columns[state][row],)
    assert failure.mismatches[0].observed is broken[row]
    assert failure.primitive is not None
    assert m.states[state] in failure.sentence and failure.mismatches[0].label in failure.sentence


@pytest.mark.parametrize(("name", "state"), _transitions(), ids=_ids(_transitions()))
def test_every_stalled_transition_is_a_postcondition_failure(name: str, state: int) -> None:
    m = MACHINES[name]
    outcome = execute(m, _world(m, {state: [[(math.inf, m.columns[state])]]}))
    failure = outcome.failure
    assert failure is not None and failure.kind is FailureKind.POSTCONDITION
    assert failure.index == state
    assert [x.row for x in failure.mismatches] == list(m.changes(state))
    for x in failure.mismatches:
        assert x.expected == (m.columns[state + 1][x.row],)
        assert x.observed is m.columns[state][x.row]
        assert x.label in failure.sentence
    assert failure.primitive == m.outputs[state][-1].label
    assert outcome.retries == m.retry  # every retry was spent on the stall


def _partial_stalls() -> list[tuple[str, int, int]]:
    return [(name, i, r) for name, i in _transitions() for r in MACHINES[name].changes(i)]


@pytest.mark.parametrize(("name", "state", "row"), _partial_stalls(), ids=_ids(_partial_stalls()))
def test_a_postcondition_failure_names_exactly_the_relation_that_did_not_change(
    name: str, state: int, row: int
) -> None:
    m = MACHINES[name]
    almost = column_with(m.columns[state + 1], {row: m.columns[state][row]})
    scripts = {state: [[(_length(m, state), m.columns[state]), (math.inf, almost)]]}
    failure = execute(m, _world(m, scripts)).failure
    assert failure is not None and failure.kind is FailureKind.POSTCONDITION
    assert failure.index == state
    assert [x.row for x in failure.mismatches] == [row]


@pytest.mark.parametrize(("name", "state", "row"), _cells("variable"), ids=_ids(_cells("variable")))
def test_every_variable_row_out_of_the_chain_is_an_unexpected_change(name: str, state: int, row: int) -> None:
    m = MACHINES[name]
    cols = m.columns
    allowed = (cols[state][row], cols[min(state + 1, m.last)][row])
    value = other_value(*allowed)
    outcome = execute(m, _world(m, _fault_in(m, state, column_with(cols[state], {row: value}))))
    failure = outcome.failure
    assert failure is not None and failure.kind is FailureKind.UNEXPECTED_CHANGE
    assert failure.index == state
    assert [x.row for x in failure.mismatches] == [row]
    assert failure.mismatches[0].observed is value
    assert set(failure.mismatches[0].expected) == set(allowed)


def _flickers() -> list[tuple[str, int, int]]:
    return [
        (name, s, r)
        for name, m in MACHINES.items()
        if m.debounce > 1
        for s in range(m.last)
        for r in m.watched
    ]


@pytest.mark.parametrize(("name", "state", "row"), _flickers(), ids=_ids(_flickers()))
def test_flicker_shorter_than_the_debounce_raises_nothing(name: str, state: int, row: int) -> None:
    m = MACHINES[name]
    cols = m.columns
    dt = _world(m).dt
    blip = (m.debounce - 1) * dt
    half = _length(m, state) / 2
    # A value that would be a failure if it lasted: outside the chain here.
    flicked = column_with(cols[state], {row: other_value(cols[state][row], cols[state + 1][row])})
    scripts = {
        state: [[(half, cols[state]), (blip, flicked), (half - blip, cols[state]), (0.0, cols[state + 1])]]
    }
    outcome = execute(m, _world(m, scripts))
    assert outcome.success, outcome.failure
    # The same fault held one sample longer is seen: the test above is not vacuous.
    held = {state: [[(half, cols[state]), (blip + dt, flicked), (math.inf, cols[state])]]}
    failure = execute(m, _world(m, held)).failure
    assert failure is not None and failure.kind in (
        FailureKind.CONSTANT_VIOLATION,
        FailureKind.UNEXPECTED_CHANGE,
    )
    assert [x.row for x in failure.mismatches] == [row]


def _unwatched() -> list[tuple[str, int]]:
    return [(name, r) for name, m in MACHINES.items() for r in range(6) if not m.mask[r]]


@pytest.mark.parametrize(("name", "row"), _unwatched(), ids=_ids(_unwatched()))
def test_dont_care_rows_are_ignored_whatever_they_do(name: str, row: int) -> None:
    m = MACHINES[name]
    scripts = {
        s: [
            [
                (_length(m, s) / 2, column_with(m.columns[s], {row: other_value(m.columns[s][row])})),
                (0.0, column_with(m.columns[s + 1], {row: "A"})),
            ]
        ]
        for s in range(m.last)
    }
    outcome = execute(m, _world(m, scripts, initial=column_with(m.columns[0], {row: "T"})))
    assert outcome.success, outcome.failure


@pytest.mark.parametrize(("name", "state"), _transitions(), ids=_ids(_transitions()))
def test_retry_recovers_a_stall_that_clears_on_the_second_try(name: str, state: int) -> None:
    m = MACHINES[name]
    cols = m.columns
    nominal = [(_length(m, state), cols[state]), (0.0, cols[state + 1])]
    world = _world(m, {state: [[(math.inf, cols[state])], nominal]})
    events = []
    outcome = execute(m, world, retry=1, listener=events.append)
    assert outcome.success, outcome.failure
    assert outcome.retries == 1
    assert [e.data["attempt"] for e in events if e.kind is EventKind.RETRY] == [1]
    assert [s for _, s, _ in world.starts if s is not None].count(state) == 2
    # Without the retry the same world fails.
    failure = execute(m, _world(m, {state: [[(math.inf, cols[state])], nominal]}), retry=0).failure
    assert failure is not None and failure.kind is FailureKind.POSTCONDITION


def _watched() -> list[tuple[str, int]]:
    return [(name, r) for name, m in MACHINES.items() for r in m.watched]


@pytest.mark.parametrize(("name", "row"), _watched(), ids=_ids(_watched()))
def test_a_start_off_column_one_is_a_precondition_failure(name: str, row: int) -> None:
    m = MACHINES[name]
    initial = column_with(m.columns[0], {row: other_value(m.columns[0][row])})
    world = _world(m, initial=initial)
    outcome = execute(m, world)
    failure = outcome.failure
    assert failure is not None and failure.kind is FailureKind.PRECONDITION
    assert failure.index == 0 and [x.row for x in failure.mismatches] == [row]
    assert [s for _, s, _ in world.starts] == [None]  # no primitive was ever started


@pytest.mark.parametrize(("name", "state"), _transitions(), ids=_ids(_transitions()))
def test_a_state_longer_than_its_timeout_times_out(name: str, state: int) -> None:
    m = MACHINES[name]
    limit = _length(m, state) / 2
    short = dataclasses.replace(
        m, timeouts=tuple(limit if i == state else t for i, t in enumerate(m.timeouts))
    )
    world = _world(short)
    failure = execute(short, world).failure
    assert failure is not None and failure.kind is FailureKind.TIMEOUT
    assert failure.index == state
    entered = next(t for t, s, _ in world.starts if s == state)
    assert limit < failure.time - entered <= limit + 2 * world.dt
    assert [x.row for x in failure.mismatches] == list(m.changes(state))


@pytest.mark.parametrize(("name", "state"), _transitions(), ids=_ids(_transitions()))
def test_a_primitive_that_raises_is_a_primitive_failure(name: str, state: int) -> None:
    m = MACHINES[name]
    label = m.outputs[state][-1].label
    first = next(i for i, outputs in enumerate(m.outputs) if label in [p.label for p in outputs])
    failure = execute(m, _world(m, failing={label: "target out of reach"})).failure
    assert failure is not None and failure.kind is FailureKind.PRIMITIVE
    assert failure.index == first and failure.primitive == label
    assert "target out of reach" in failure.sentence


@pytest.mark.parametrize("name", list(MACHINES))
def test_max_time_stops_a_run(name: str) -> None:
    m = MACHINES[name]
    failure = execute(m, _world(m), max_time=DURATION).failure
    assert failure is not None and failure.kind is FailureKind.TIMEOUT and "max_time" in failure.sentence


def test_without_finish_the_run_ends_at_the_final_transition() -> None:
    m = MACHINES["put_on"]
    cols = m.columns
    early = {m.last - 1: [[(0.0, cols[m.last])]]}
    finished = execute(m, _world(m, early))
    cut = execute(m, _world(m, early), finish=False)
    assert finished.success and cut.success
    assert cut.time < finished.time  # the move home was cut short


def test_failure_sentence_names_the_slip() -> None:
    m = MACHINES["put_on"]
    slipped = column_with(m.columns[2], {0: "N"})
    failure = execute(m, _world(m, _fault_in(m, 2, slipped)), names={"obj1": "the cup"}).failure
    assert failure.sentence == (
        "In S3, while move(onto_obj2) ran, R1 r(tool,obj1) became N (tactile) but the chain expects T: "
        "the cup slipped out of the hand."
    )
    record = failure.as_dict()
    assert record["kind"] == "unexpected_change"
    assert record["mismatches"][0] == {
        "row": 0,
        "relation": "R1 r(tool,obj1)",
        "roles": ["tool", "obj1"],
        "expected": ["T"],
        "observed": "N",
        "sensor": "tactile",
    }


def test_the_documented_example_of_secrun_testing_runs(monkeypatch: pytest.MonkeyPatch) -> None:
    doc = secrun.testing.__doc__
    example = doc[doc.index("::\n") + 3 :]
    monkeypatch.chdir(REPO)
    exec(compile(textwrap.dedent(example), "secrun.testing example", "exec"), {})
    for name in secrun.testing.__all__:
        assert getattr(secrun.testing, name) is not None
