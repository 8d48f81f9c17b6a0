"""The fault catalogue: what can go wrong in a run, produced on demand (``secrun ... --inject``).

Physical faults act on the MuJoCo simulation itself (:mod:`~secrun.sim.faults.physical`):

| fault | what happens |
|---|---|
| ``knock`` | a push on an object (obj2 knocked off the table while the cup is carried) |
| ``remove`` | an object taken out of the scene: it becomes absent (A) to the camera |
| ``displace`` | an object moved by an offset (the grasp closes on nothing; the push misses) |
| ``slip`` | the held object's grip gives way and it slides out of the hand |
| ``block`` | an obstacle in the way, or the object pinned: an expected change stalls |
| ``unreachable`` | an object moved out of the arm's reach: the next move toward it cannot be planned |
| ``stall`` | the arm, the hand or the whole robot locked where it is |

Sensor faults act on one relation row and wrap any world (:mod:`~secrun.sim.faults.sensor`): ``flicker``,
``stuck``, ``delay``. Perturbations the chain must tolerate (:mod:`~secrun.sim.faults.perturb`): ``noise``,
``mass``, ``friction``. How each is written: :mod:`~secrun.sim.faults.syntax`; triggered and timed:
:mod:`~secrun.sim.faults.base`. Each fault's file also makes its cases of the suite generated from an
action's matrix (:mod:`~secrun.sim.faults.suite`, :mod:`~secrun.sim.faults.generators`).

Use::

    world, hooks = inject(world, ["knock@S3:role=obj2"], machine)
    outcome = execute(machine, world, hooks=hooks)
    check_made(hooks)  # a fault whose trigger never came in a run that succeeded is an error

A fault this scene or run cannot make (a fixed table knocked, no room for an obstacle) is a
:class:`~secrun.exceptions.FaultNotMade`: raised by ``inject`` when the scene tells, by ``execute`` at the
fault's onset when only the onset tells, and by ``check_made`` after a run that succeeded without it.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from secrun.fsm import Machine, World
from secrun.sim.faults import block, displace, knock, perturb, remove, sensor, slip, stall, unreachable
from secrun.sim.faults.base import CannotApply, Fault, Phase, check_made
from secrun.sim.faults.sensor import SensedWorld, SensorFault
from secrun.sim.faults.syntax import (
    FAULTS,
    TRIGGER_KEYS,
    FaultSpec,
    Row,
    Trigger,
    build_fault,
    describe_catalogue,
    parse_fault,
)

# The modules above register their faults, and the suite's generators of their cases, on import (a fault is
# one file: its class and its cases); naming them here keeps the imports deliberate.
_CATALOGUE = (block, displace, knock, perturb, remove, sensor, slip, stall, unreachable)


def build_faults(specs: Sequence[Fault | FaultSpec | str], machine: Machine | None = None) -> list[Fault]:
    """Faults from their written forms (already-built faults pass through), checked against ``machine``.

    Raises:
        FaultError: a fault, parameter, state, primitive or row that does not exist (the valid ones listed).
    """
    return [spec if isinstance(spec, Fault) else build_fault(spec, machine) for spec in specs]


def inject(
    world: World,
    specs: Sequence[Fault | FaultSpec | str],
    machine: Machine | None = None,
    seed: int = 0,
) -> tuple[World, tuple[Fault, ...]]:
    """Binds faults to ``world``: returns the world to run (wrapped when there are sensor faults) and the
    faults, to pass to :func:`secrun.fsm.execute` as hooks.

    Args:
        world: the world the faults act on (physical faults need a MuJoCo world).
        specs: the faults, written (``"knock@S3:role=obj2"``) or built.
        machine: the machine that will run, to check states and primitives named by triggers.
        seed: seeds each fault's own random generator (flicker), so a run is repeatable.

    Raises:
        FaultError: a fault, parameter, state or primitive that does not exist.
        FaultNotMade: a fault this world or scene cannot make (an unbound role, no physics, a fixed object
            to move, the robot's hand to take away).
    """
    faults = build_faults(specs, machine)
    for index, fault in enumerate(faults):
        fault.bind(world, np.random.default_rng([seed, index]))
    readings = [f for f in faults if isinstance(f, SensorFault)]
    return (SensedWorld(world, readings) if readings else world), tuple(faults)


__all__ = (
    "FAULTS",
    "TRIGGER_KEYS",
    "CannotApply",
    "Fault",
    "FaultSpec",
    "Phase",
    "Row",
    "SensedWorld",
    "SensorFault",
    "Trigger",
    "build_fault",
    "build_faults",
    "check_made",
    "describe_catalogue",
    "inject",
    "parse_fault",
)
