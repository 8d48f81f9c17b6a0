"""Every action's failure-injection suite, generated from its matrix, run in MuJoCo and judged.

Parametrised over the files on disk: each action's cases come from its own SEC and a nominal run of its
default scene, so a new action brings its cases. A detectable case must be detected *and* attributed as
its matrix predicts (kind, state, relation); an undetectable one must raise no alarm; every case that is
not detectable says why. The sensor faults give the same diagnosis on a scripted world (no physics) as in
MuJoCo: one semantics for both worlds.
"""

from __future__ import annotations

from functools import cache
from pathlib import Path

import pytest

from secrun.fsm import Machine, compile_file, execute
from secrun.paths import ACTIONS
from secrun.sim.faults import build_fault, inject
from secrun.sim.faults.coverage import Verdict, judge, plan, run_case
from secrun.sim.faults.suite import Case, Status
from secrun.spec import PAIRS, RelationType
from secrun.testing import ScriptedWorld

ACTION_FILES = sorted(ACTIONS.glob("*.yaml"))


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
        f"{observed.sentence or observed.skipped}"
    )
    if case.status is Status.DETECTABLE:
        assert observed.onset is not None and observed.time >= observed.onset, "detected after the fault"


def _recovery_cases() -> list:
    out = []
    for path in ACTION_FILES:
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
    assert case.expected.row in {m.row for m in failure.mismatches}, failure.sentence


def test_the_cases_name_rows_by_their_roles() -> None:
    cases, _ = _plan(ACTIONS / "put_on.yaml")
    knock = next(c for c in cases if c.kind == "knock" and c.status is Status.DETECTABLE)
    assert knock.row == 5 and PAIRS[knock.row][0].value in knock.fault, "put_on knocks obj2, its R6 partner"
    assert knock.cell.endswith("R6 r(obj2,place)")
