"""Testing with secrun: a scripted world for the machine alone, and MuJoCo runs with faults for your own
failure-injection tests, with assertions that print the whole diagnosis when they fail.

- :class:`ScriptedWorld` (:mod:`.scripted`): a :class:`secrun.fsm.World` played from a script — no
  physics — to test an action's logic, its monitor and every failure kind in milliseconds.
- :func:`run_action` (:mod:`.runs`): the action in MuJoCo in its scene, with faults (``--inject``'s
  syntax, ``secrun inject --list``), its trace kept.
- :func:`assert_fails`, :func:`assert_succeeds`, :func:`describe` (:mod:`.asserts`).
- a pytest plugin (:mod:`.plugin`), loaded by pytest itself: fixtures ``secrun_run`` and ``secrun_machine``.

An action is named by a shipped action's name (``"put_on"``) or by a path: absolute, or relative to the
folder of the test file, wherever pytest is started from (:mod:`.locate`); a name that is neither raises
:class:`NoSuchFile`, saying what was tried and what secrun ships.

Typical use, in a user's own test::

    import math

    import secrun
    from secrun.fsm import FailureKind, execute
    from secrun.testing import ScriptedWorld, assert_fails, run_action

    machine = secrun.compile("put_on")
    assert execute(machine, ScriptedWorld.nominal(machine)).success
    # The grasp in S1 closes on nothing: R1 never becomes T, and the failure says so.
    stalled = ScriptedWorld.nominal(machine, scripts={0: [[(math.inf, machine.columns[0])]]})
    outcome = execute(machine, stalled)
    assert outcome.failure.kind is FailureKind.POSTCONDITION
    assert outcome.failure.mismatches[0].label == "R1 r(tool,obj1)"
    # The same, in MuJoCo: the cup is moved away as the hand comes down to grasp it.
    run = run_action("put_on", inject=["displace@S1:role=obj1,at=2"], retry=0)
    assert_fails(run, kind="postcondition", state="S1", relation="R1")
"""

from secrun.testing.asserts import assert_fails, assert_succeeds, describe
from secrun.testing.locate import NoSuchFile
from secrun.testing.runs import ActionRun, run_action
from secrun.testing.scripted import (
    DEFAULT_DT,
    DEFAULT_DURATION,
    RelationsLike,
    ScriptedWorld,
    Segment,
    column_with,
    duration_of,
    other_value,
    relations,
)

__all__ = (
    "DEFAULT_DT",
    "DEFAULT_DURATION",
    "ActionRun",
    "NoSuchFile",
    "RelationsLike",
    "ScriptedWorld",
    "Segment",
    "assert_fails",
    "assert_succeeds",
    "column_with",
    "describe",
    "duration_of",
    "other_value",
    "relations",
    "run_action",
)
