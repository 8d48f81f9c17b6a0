"""For any valid SEC, replaying its own columns succeeds and replaying them out of order never does."""

from __future__ import annotations

from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

from secrun.fsm import compile_action, execute
from secrun.spec import PAIR_NAMES, Action
from secrun.testing import ScriptedWorld

VALUES = ("N", "T", "A")
TYPES = ("variable", "constant", "dont_care")


@st.composite
def actions(draw: st.DrawFn) -> Action:
    """A random action whose SEC the compiler accepts: every column differs from the previous one on a
    watched row, constant rows are constant, variable rows change."""
    m = draw(st.integers(2, 7))
    types = draw(st.lists(st.sampled_from(TYPES), min_size=6, max_size=6))
    assume("variable" in types)
    variable = [r for r, t in enumerate(types) if t == "variable"]
    rows = [[draw(st.sampled_from(VALUES))] for _ in range(6)]
    for _ in range(1, m):
        changing = draw(st.sets(st.sampled_from(variable), min_size=1))
        for r in range(6):
            previous = rows[r][-1]
            if r in changing:
                rows[r].append(draw(st.sampled_from([v for v in VALUES if v != previous])))
            elif types[r] == "dont_care":
                rows[r].append(draw(st.sampled_from(VALUES)))
            else:
                rows[r].append(previous)
    # A variable row that happened never to change is, in truth, constant.
    types = ["constant" if t == "variable" and len(set(rows[r])) == 1 else t for r, t in enumerate(types)]
    outputs = {f"S{i}": [{"move": "home"}] * draw(st.integers(1, 3)) for i in range(1, m)}
    return Action.model_validate(
        {
            "name": "random",
            "roles": {"tool": "hand", "obj1": "graspable", "obj2": "support", "place": "surface"},
            "relations": {pair: [types[r], "vision"] for r, pair in enumerate(PAIR_NAMES)},
            "sec": {pair: " ".join(rows[r]) for r, pair in enumerate(PAIR_NAMES)},
            "states": outputs,
            "thresholds": {"debounce": draw(st.integers(1, 4))},
        }
    )


@settings(max_examples=200, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(actions())
def test_replaying_the_sec_own_columns_succeeds(action: Action) -> None:
    machine = compile_action(action, "random.yaml")
    assert execute(machine, ScriptedWorld.replay(machine)).success
    assert execute(machine, ScriptedWorld.nominal(machine)).success


@settings(max_examples=200, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(actions(), st.data())
def test_replaying_the_columns_out_of_order_never_succeeds(action: Action, data: st.DataObject) -> None:
    machine = compile_action(action, "random.yaml")
    order = data.draw(st.permutations(range(machine.n_states)))
    # Out of order means a different chain on the watched rows (equal columns may swap harmlessly).
    assume([machine.pick(machine.columns[c]) for c in order] != [machine.pick(c) for c in machine.columns])
    outcome = execute(machine, ScriptedWorld.replay(machine, order))
    assert not outcome.success
    assert outcome.failure is not None
