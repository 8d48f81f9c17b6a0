"""The failure-injection suite of an action, generated from its own matrix (not hand-picked).

Every cell of the chain is a failure hypothesis, and each gets the faults that can test it, with the
diagnosis the matrix predicts (kind, state, relation). :func:`generate` only walks the cells; each fault's
own file makes its cases for the kind of cell it tests (:mod:`.generators`), and says there what they are:

- **every constant cell** (row r constant, state i): ``knock`` and ``remove`` halfway through the state
  → ``constant_violation`` in S_i on r (:mod:`.knock`, :mod:`.remove`);
- **every expected change** (row r changes from column i to i+1): ``stall`` (the robot, or the hand where
  it grasps or lets go), ``displace``, ``block``, ``slip`` → mostly ``postcondition`` in S_i naming r, or
  what the fault breaks first (:mod:`.stall`, :mod:`.displace`, :mod:`.block`, :mod:`.slip`);
- **each state** with a successor: a slip in the pads just after a lift (:mod:`.slip`); ``unreachable``,
  what its moves go to moved out of reach → a ``primitive`` failure (:mod:`.unreachable`);
- **each relation row**: ``stuck``, ``delay`` where it should change, ``flicker`` where it should hold
  (:mod:`.sensor`).

A case no sensor of the chain can see is listed as *undetectable* with its reason (a fault on a
``dont_care`` row; a constant row stuck at its only value) and run to check it raises no alarm; a case a
fault cannot make is listed as *inapplicable* with its reason (the place cannot be moved; a state too
short for a fault to land in it) and not run. Timing comes from a nominal run (:mod:`.profile`).
"""

from __future__ import annotations

# The package imports every fault file, registering its generators, before any of its modules (this one
# too); named here because generate relies on it.
import secrun.sim.faults  # noqa: F401
from secrun.fsm import Machine
from secrun.sim.faults.cells import Case, Cell, ChainView, Expected, Status
from secrun.sim.faults.generators import CellKind, run
from secrun.sim.faults.profile import Profile
from secrun.spec import Action


def generate(machine: Machine, action: Action, profile: Profile) -> list[Case]:
    """The suite of ``action`` (compiled to ``machine``), timed from ``profile`` (its nominal run): every
    registered generator on every cell of its kind, in the order :mod:`.generators` describes."""
    chain = ChainView(machine, action, profile)

    def cell(kind: CellKind, state: int, row: int | None) -> Cell:
        return Cell(chain, kind.family, state, row)

    for state in range(machine.n_states):
        for row in machine.constant_rows:
            run(CellKind.CONSTANT, cell(CellKind.CONSTANT, state, row))
        if state < machine.last:
            for row in machine.changes(state):
                run(CellKind.CHANGE, cell(CellKind.CHANGE, state, row))
            run(CellKind.STATE, cell(CellKind.STATE, state, None))
            run(CellKind.REACH, cell(CellKind.REACH, state, None))
    for row in range(6):
        run(CellKind.SENSOR_ROW, cell(CellKind.SENSOR_ROW, 0, row))
        if not machine.mask[row]:
            continue  # a row the chain does not watch has no state of its own to test
        for state in chain.changing(row):
            run(CellKind.SENSOR_CHANGE, cell(CellKind.SENSOR_CHANGE, state, row))
        for state in chain.steady(row):
            run(CellKind.SENSOR_HOLD, cell(CellKind.SENSOR_HOLD, state, row))
    return chain.cases


__all__ = ("Case", "Expected", "Status", "generate")
