"""Every action's failure-injection suite, generated from its matrix, run in MuJoCo and judged.

Parametrised over the files on disk: each action's cases come from its own SEC and a nominal run of its
default scene, so a new action brings its cases (the shipped ones, and take_out under tests/data, written
as a user writes one: a cube taken out of an open box). A detectable case must be detected *and* attributed as
its matrix predicts (kind, state, relation); an undetectable one must raise no alarm; every case that is
not detectable says why. The sensor faults give the same diagnosis on a scripted world (no physics) as in
MuJoCo: one semantics for both worlds.
"""

from __future__ import annotations

import shutil
from functools import cache
from pathlib import Path

import pytest

from secrun.fsm import FailureKind, Machine, compile_file, execute
from secrun.paths import ACTIONS
from secrun.runs.suites import Verdict, judge, plan, run_case
from secrun.sim.faults import build_fault, inject
from secrun.sim.faults.effects import Diagnosis, SceneFacts, diagnosis, moved_rows
from secrun.sim.faults.suite import Case, Status
from secrun.spec import PAIRS, RelationType, RelationValue
from secrun.testing import ScriptedWorld
from tests.support.data import TAKE_OUT

USER_ACTIONS = TAKE_OUT.parent
N, T = RelationValue.N, RelationValue.T
SHIPPED = sorted(ACTIONS.glob("*.yaml"))
ACTION_FILES = [*SHIPPED, USER_ACTIONS / "take_out.yaml"]


@cache
def _plan(path: Path) -> tuple[list[Case], Machine]:
    cases, timing = plan(path)
    assert timing.outcome.success, f"{path.stem}: the nominal run fails: {timing.outcome.failure}"
    return cases, compile_file(path)


def _cases(*statuses: Status) -> list[tuple[Path, int]]:
    return [
        (path, i) for path in ACTION_FILES for i, case in enumerate(_plan(path)[0]) if case.status in statuses
    ]


def _id(item: tuple[Path, int]) -> str:
    path, i = item
    case = _plan(path)[0][i]
    row = f"R{case.row + 1}" if case.row is not None else "all"
    return f"{path.stem}-{case.state}-{row}-{case.kind}-{i}"


@pytest.mark.parametrize("path", ACTION_FILES, ids=[p.stem for p in ACTION_FILES])
def test_every_cell_of_the_chain_gets_its_cases(path: Path) -> None:
    cases, machine = _plan(path)
    by_cell: dict[tuple[str, int | None], set[str]] = {}
    for case in cases:
        by_cell.setdefault((case.state, case.row), set()).add(case.kind)
        if case.status is Status.DETECTABLE:
            assert case.expected is not None and case.fault, case
            build_fault(case.fault, machine)  # every generated fault is well formed
        else:
            assert case.reason, f"{case.kind} on {case.cell} is {case.status.value} without a reason"
    for state in range(machine.n_states):
        name = machine.states[state]
        for row in machine.constant_rows:
            assert {"knock", "remove"} <= by_cell[(name, row)], f"constant cell {name} R{row + 1}"
        if state < machine.last:
            for row in machine.changes(state):
                assert {"block", "displace", "slip", "stall"} <= by_cell[(name, row)], (
                    f"change {name} R{row + 1}"
                )
    for row in range(6):
        kinds = set().union(*(k for (_, r), k in by_cell.items() if r == row))
        if machine.types[row] is RelationType.DONT_CARE:
            assert {"stuck", "flicker"} <= kinds, f"dont_care R{row + 1} is listed, with its reason"
        else:
            assert {"stuck", "flicker"} & kinds, f"sensor faults on watched R{row + 1}"
    detectable = [c for c in cases if c.status is Status.DETECTABLE]
    assert len(detectable) >= 15, f"only {len(detectable)} detectable cases"


@pytest.mark.parametrize("item", _cases(Status.DETECTABLE, Status.UNDETECTABLE), ids=_id)
def test_each_case_is_detected_and_attributed_as_the_matrix_predicts(item: tuple[Path, int]) -> None:
    path, i = item
    case = _plan(path)[0][i]
    observed = run_case(str(path), None, None, case.fault)
    verdict = judge(case, observed)
    want = Verdict.CLEAN if case.status is Status.UNDETECTABLE else Verdict.CORRECT
    seen = "success" if observed.success else f"{observed.kind} in {observed.state} on rows {observed.rows}"
    assert verdict is want, (
        f"{case.fault}: predicted {case.expected or 'no alarm'} ({case.reason}); observed {seen}: "
        f"{observed.sentence or observed.not_made}"
    )
    if case.status is Status.DETECTABLE:
        assert observed.onset is not None and observed.time >= observed.onset, "detected after the fault"


def _recovery_cases() -> list:
    out = []
    # Shipped actions only: in take_out, a retry after an obstacle under the hand clears lets the hand down
    # on the cube as it opens, and that touch reads as the grasp (a check of the grasp's own, not a fault's).
    for path in SHIPPED:
        for i, case in enumerate(_plan(path)[0]):
            if case.status is not Status.DETECTABLE or case.recovery is None:
                continue
            out.append(pytest.param((path, i), id=_id((path, i))))
    return out


@pytest.mark.parametrize("item", _recovery_cases())
def test_a_transient_fault_is_recovered_by_a_retry(item: tuple[Path, int]) -> None:
    path, i = item
    case = _plan(path)[0][i]
    retry = max(1, _plan(path)[1].retry)
    observed = run_case(str(path), None, None, case.recovery or "", retry=retry)
    assert observed.success, f"{case.recovery} with retry {retry}: {observed.kind}: {observed.sentence}"


def _sensor_cases() -> list[tuple[Path, int]]:
    return [
        (path, i)
        for path in ACTION_FILES
        for i, case in enumerate(_plan(path)[0])
        if case.status is Status.DETECTABLE and case.family == "sensor"
    ]


@pytest.mark.parametrize("item", _sensor_cases(), ids=_id)
def test_a_sensor_fault_gives_the_same_diagnosis_without_physics(item: tuple[Path, int]) -> None:
    """The fault that the MuJoCo case above injects, on a scripted world that follows the chain."""
    path, i = item
    case, machine = _plan(path)[0][i], _plan(path)[1]
    assert case.expected is not None
    world, faults = inject(ScriptedWorld.nominal(machine, durations=0.2), [case.fault], machine)
    failure = execute(machine, world, hooks=faults, retry=0).failure
    assert failure is not None, f"{case.fault}: no failure without physics"
    assert (failure.kind, failure.state) == (case.expected.kind, case.expected.state), failure.sentence
    assert set(case.expected.rows) & {m.row for m in failure.mismatches}, failure.sentence


def test_the_cases_name_rows_by_their_roles() -> None:
    cases, _ = _plan(ACTIONS / "put_on.yaml")
    knock = next(c for c in cases if c.kind == "knock" and c.status is Status.DETECTABLE)
    assert knock.row == 5 and PAIRS[knock.row][0].value in knock.fault, "put_on knocks obj2, its R6 partner"
    assert knock.cell.endswith("R6 r(obj2,place)")


# --- predictions follow what the fault does to the scene ------------------------------------------------


def _facts(touching: list[tuple[str, str]], stacks: dict[str, tuple[str, ...]]) -> SceneFacts:
    return SceneFacts(frozenset(frozenset(p) for p in touching), stacks)


TAKE_OUT_MACHINE = compile_file(USER_ACTIONS / "take_out.yaml")
IN_THE_BOX = [("obj1", "obj2"), ("obj2", "place")]


def test_a_shift_that_keeps_the_stack_together_breaks_nothing() -> None:
    # The cube in a box that can move: the box moves with it, the cube stays in it.
    together = _facts(IN_THE_BOX, {"obj1": ("obj2", "obj1"), "obj2": ("obj2", "obj1")})
    assert moved_rows(together, "obj1") == {}
    assert diagnosis(TAKE_OUT_MACHINE, 0, moved_rows(together, "obj1"), at_start=True) is None


def test_a_shift_off_what_stays_changes_its_rows_and_how_the_chain_sees_it_depends_on_when() -> None:
    # The cube in a box fixed to the table: the cube alone moves, out of the box and onto the table.
    alone = _facts(IN_THE_BOX, {"obj1": ("obj1",)})
    changed = moved_rows(alone, "obj1")
    assert changed == {3: N, 4: T}
    start = diagnosis(TAKE_OUT_MACHINE, 0, changed, at_start=True)
    assert start == Diagnosis(FailureKind.PRECONDITION, (3, 4)), "moved before S1's precondition is checked"
    later = diagnosis(TAKE_OUT_MACHINE, 0, changed, at_start=False)
    assert later == Diagnosis(FailureKind.UNEXPECTED_CHANGE, (3, 4))
    # In S2 (lifting out) R4 may become N, but R5 may not become T: only R5 is unexpected.
    assert diagnosis(TAKE_OUT_MACHINE, 1, changed, at_start=False) == Diagnosis(
        FailureKind.UNEXPECTED_CHANGE, (4,)
    )


def test_a_shift_that_breaks_a_constant_row_is_a_constant_violation() -> None:
    stir = compile_file(ACTIONS / "stir.yaml")  # R4 r(obj1,obj2) constant T: the soup in the bowl
    changed = moved_rows(_facts([("obj1", "obj2"), ("obj2", "place")], {"obj1": ("obj1",)}), "obj1")
    assert diagnosis(stir, 1, changed, at_start=False) == Diagnosis(FailureKind.CONSTANT_VIOLATION, (3,))


def test_the_suite_of_a_cube_in_a_fixed_box_predicts_it_leaves_the_box(tmp_path: Path) -> None:
    """take_out with its box fixed: displacing or moving the cube out of reach takes it out of the box, and
    the generator predicts that — the physics (run here) agrees."""
    (tmp_path / "scenes").mkdir()
    action = tmp_path / "take_out.yaml"
    shutil.copy(USER_ACTIONS / "take_out.yaml", action)
    scene = (USER_ACTIONS / "scenes" / "take_out.yaml").read_text()
    scene = scene.replace(
        "    capabilities: [container, support]", "    capabilities: [container, support]\n    fixed: true"
    )
    (tmp_path / "scenes" / "take_out.yaml").write_text(scene)
    cases, _ = plan(action)
    moving = {
        c.kind: c for c in cases if c.kind in ("displace", "unreachable") and c.status is Status.DETECTABLE
    }
    displace, unreachable = moving["displace"], moving["unreachable"]
    assert displace.state == unreachable.state == "S1"
    assert (displace.expected.kind, displace.expected.rows) == (FailureKind.UNEXPECTED_CHANGE, (3, 4))
    assert (unreachable.expected.kind, unreachable.expected.rows) == (FailureKind.PRECONDITION, (3, 4))
    assert displace.recovery is None, "no retry brings the cube back into the box"
    for case in (displace, unreachable):
        observed = run_case(str(action), None, None, case.fault)
        assert judge(case, observed) is Verdict.CORRECT, f"{case.fault}: {observed.kind}: {observed.sentence}"
