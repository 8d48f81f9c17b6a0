"""A fault is one file: its class (in ``FAULTS``) and the generators of its suite's cases, registered in that
same module; the perturbations, which the suite has no case of, say so in theirs. Cheap: nothing runs."""

from __future__ import annotations

import pytest

from secrun.sim.faults import FAULTS
from secrun.sim.faults.generators import GENERATORS, NO_CASES, CellKind, Generator, generates
from secrun.sim.faults.knock import Knock

ALL: list[Generator] = [g for kind in CellKind for g in GENERATORS[kind]]


def test_every_fault_has_its_generators_in_its_own_file() -> None:
    for name, cls in FAULTS.items():
        mine = [g for g in ALL if g.fault is cls]
        if name in NO_CASES:
            assert not mine, f"{name} is said to have no cases, yet {mine[0].make.__qualname__} makes some"
            continue
        assert mine, f"{name} ({cls.__module__}) registers no generator, nor says why it has no cases"
        assert {g.module for g in mine} == {cls.__module__}


def test_only_the_perturbations_have_no_cases() -> None:
    assert set(NO_CASES) == {"noise", "mass", "friction"}
    assert {FAULTS[name].__module__ for name in NO_CASES} == {"secrun.sim.faults.perturb"}


def test_the_generators_modules_are_the_fault_modules() -> None:
    faults = {cls.__module__ for name, cls in FAULTS.items() if name not in NO_CASES}
    assert {g.module for g in ALL} == faults
    assert all(g.fault in FAULTS.values() for g in ALL)


def test_each_kind_runs_its_shipped_generators_in_their_order() -> None:
    # The order a cell's cases come out in (kept by the listings and coverage); a new fault may slot in.
    shipped = {
        CellKind.CONSTANT: ["knock", "remove"],
        CellKind.CHANGE: ["stall", "stall", "displace", "block", "slip"],
        CellKind.STATE: ["slip"],
        CellKind.REACH: ["unreachable"],
        CellKind.SENSOR_ROW: ["stuck", "delay", "flicker"],
        CellKind.SENSOR_CHANGE: ["stuck", "delay"],
        CellKind.SENSOR_HOLD: ["flicker"],
    }
    for kind, names in shipped.items():
        orders = [g.order for g in GENERATORS[kind]]
        assert orders == sorted(set(orders)), kind
        assert [g.fault.name for g in GENERATORS[kind] if g.fault.name in names] == names, kind


def test_a_generator_outside_its_faults_file_or_on_a_taken_order_is_refused() -> None:
    def elsewhere(cell: object) -> None:
        pass

    with pytest.raises(ValueError, match="register it in secrun.sim.faults.knock"):
        generates(Knock, CellKind.CONSTANT, order=99)(elsewhere)
    elsewhere.__module__ = Knock.__module__
    with pytest.raises(ValueError, match="share order 10"):
        generates(Knock, CellKind.CONSTANT, order=10)(elsewhere)
    assert elsewhere not in [g.make for g in ALL]
