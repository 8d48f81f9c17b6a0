"""A fault that cannot be made is bad input, never a run that goes on without it.

Every way each fault can fail to be made, as the code has them: what the built scene tells is refused when
the fault is bound, before any physics; what only the onset tells stops the run there, the reason the
last event; a trigger that never came in a run that succeeded is refused after it. In a generated suite
such a case counts as "not made". The command line's one line and exit 2: tests/cli/test_cli_inject.py.
"""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest

from secrun.exceptions import FaultError, FaultNotMade, SecrunError
from secrun.fsm import EventKind, FailureKind, compile_file, execute
from secrun.paths import ACTIONS
from secrun.report.trace import read_trace
from secrun.runs.action import run_files
from secrun.runs.suites import Verdict, judge, run_case
from secrun.sim.faults import check_made, inject
from secrun.sim.faults.cells import Case, Expected, Status
from secrun.testing import ScriptedWorld, run_action
from tests.support.data import TAKE_OUT

PUT_ON = ACTIONS / "put_on.yaml"
TAKE_DOWN = ACTIONS / "take_down.yaml"


def _fixed(folder: Path, action: Path, capabilities: str) -> Path:
    """``action`` in ``folder`` with its default scene's object of ``capabilities`` fixed to the table (and
    nothing randomised)."""
    (folder / "scenes").mkdir()
    shutil.copy(action, folder / action.name)
    scene = (action.parent / "scenes" / action.name).read_text()
    scene = scene.replace(capabilities, f"{capabilities}\n    fixed: true")
    scene = scene[: scene.index("randomize:")] if "randomize:" in scene else scene
    (folder / "scenes" / action.name).write_text(scene)
    return folder / action.name


@pytest.fixture(scope="module")
def fixed_box(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """take_out with its open box fixed to the table (``fixed: true``)."""
    return _fixed(tmp_path_factory.mktemp("fixed_box"), TAKE_OUT, "    capabilities: [container, support]")


@pytest.fixture(scope="module")
def fixed_bowl(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """stir with its bowl of soup fixed to the table."""
    return _fixed(
        tmp_path_factory.mktemp("fixed_bowl"), ACTIONS / "stir.yaml", "    capabilities: [container]"
    )


# --- known from the scene: refused before any physics ----------------------------------------------------

SCENE_REFUSALS = [
    (PUT_ON, "knock:role=place", "the table (place) is fixed in the scene: it cannot be knocked"),
    (PUT_ON, "remove:role=place", "the table (place) is fixed in the scene: it cannot be taken out"),
    (PUT_ON, "remove:role=tool", "the hand (tool) is the robot's own hand: it cannot be taken out"),
    (PUT_ON, "displace@S1:role=place", "the table (place) is fixed in the scene: it cannot be moved"),
    (PUT_ON, "displace@S1:role=tool", "the hand (tool) is the robot's own hand: it cannot be moved"),
    (PUT_ON, "unreachable:role=tool", "the robot's own hand: it cannot be moved out of reach"),
    (PUT_ON, "unreachable:role=obj1,distance=1.5", "the table reaches 1.17 m from the robot base at most"),
    (PUT_ON, "block:role=place,how=pin", "the table (place) cannot be pinned: it is fixed in the scene"),
    (PUT_ON, "block:role=tool,how=pin", "the hand (tool) cannot be pinned: it is the robot's own hand"),
    (PUT_ON, "mass:role=place", "the table (place) is fixed in the scene: its mass changes nothing"),
    (ACTIONS / "stir.yaml", "friction:role=obj1", "the soup (obj1) touches nothing: its friction changes"),
    (ACTIONS / "pick_place.yaml", "knock:role=obj2", "role obj2 is not bound in this scene (bound: tool"),
]
FIXED_BOX_REFUSALS = [
    ("knock@S1:role=obj2", "the bin (obj2) is fixed in the scene: it cannot be knocked"),
    ("remove@S1:role=obj2", "the bin (obj2) is fixed in the scene: it cannot be taken out of the scene"),
    ("displace@S1:role=obj2", "the bin (obj2) is fixed in the scene: it cannot be moved"),
    ("unreachable@S1:role=obj2", "the bin (obj2) is fixed in the scene: it cannot be moved out of reach"),
    ("mass:role=obj2", "the bin (obj2) is fixed in the scene: its mass changes nothing"),
]


def _refused_before_the_run(action: Path, fault: str, message: str) -> None:
    events: list = []
    ready: list = []
    with pytest.raises(FaultNotMade) as caught:
        run_files(action, faults=[fault], listener=events.append, on_ready=ready.append)
    assert str(caught.value) == f"fault {fault!r} cannot be made in this scene: {caught.value.reason}"
    assert message in caught.value.reason, caught.value.reason
    assert caught.value.state is None and caught.value.time is None
    assert events == [] and ready == [], "refused before the run: no event, no trace begun"


@pytest.mark.parametrize(
    ("action", "fault", "message"), SCENE_REFUSALS, ids=[f for _, f, _ in SCENE_REFUSALS]
)
def test_a_fault_the_scene_cannot_make_is_refused_before_the_run(
    action: Path, fault: str, message: str
) -> None:
    _refused_before_the_run(action, fault, message)


@pytest.mark.parametrize(("fault", "message"), FIXED_BOX_REFUSALS, ids=[f for f, _ in FIXED_BOX_REFUSALS])
def test_a_fixed_object_cannot_be_knocked_moved_or_taken_away(
    fixed_box: Path, fault: str, message: str
) -> None:
    _refused_before_the_run(fixed_box, fault, message)


@pytest.mark.parametrize(
    ("fault", "message"),
    [
        ("displace@S1:role=obj1", "the bowl (obj2) is fixed in the scene: it cannot be moved"),
        ("knock:role=obj1", "the bowl (obj2) is fixed in the scene: it cannot be knocked"),
        ("unreachable:role=obj1", "the bowl (obj2) is fixed in the scene: it cannot be moved out of reach"),
        ("block:role=obj1,how=pin", "the bowl (obj2) cannot be pinned: it is fixed in the scene"),
    ],
)
def test_a_liquid_in_a_fixed_bowl_is_moved_as_the_bowl_and_refused_as_it(
    fixed_bowl: Path, fault: str, message: str
) -> None:
    _refused_before_the_run(fixed_bowl, fault, message)


def test_a_fault_of_the_simulation_in_a_scripted_world_is_not_made() -> None:
    machine = compile_file(PUT_ON)
    with pytest.raises(FaultNotMade, match="knock acts on the simulation, and this world has none"):
        inject(ScriptedWorld.nominal(machine), ["knock"], machine)


@pytest.mark.parametrize(
    ("fault", "message"),
    [
        ("block:role=tool", "an obstacle goes in the way of what the tool moves toward"),
        ("knock:direction=toward,toward=obj2,role=obj2", "toward names the object knocked"),
        ("unreachable:distance=0", "distance 0 must be positive"),
    ],
)
def test_a_fault_that_contradicts_itself_is_a_bad_fault(fault: str, message: str) -> None:
    with pytest.raises(FaultError, match=message) as caught:
        run_files(PUT_ON, faults=[fault])
    assert not isinstance(caught.value, FaultNotMade), "found as it is written, before any scene"


# --- known only at onset: the run stops there, the reason its last event ----------------------------------

ONSET_REFUSALS = [
    (PUT_ON, ("block@S2:role=obj1,at=0",), "S2", "the hand is 0 mm from the cup: no room for an obstacle"),
    (TAKE_DOWN, ("block@S1:role=obj2,at=1",), "S1", "an obstacle there would cut into the cup"),
    (
        PUT_ON,
        ("block@S1:role=obj1,at=2", "block@S1:role=obj2,at=2"),
        "S1",
        "the scene's one obstacle is already in the way of another block",
    ),
    (PUT_ON, ("slip@S1:after=0.3",), "S1", "the hand holds nothing at onset: there is no grip to give way"),
    (PUT_ON, ("slip@S3:role=obj2",), "S3", "the hand does not hold the bucket at onset (it holds the cup)"),
    (PUT_ON, ("displace@S1:role=obj1,dx=1.5,at=1",), "S1", "the cup would be moved off the table"),
    (PUT_ON, ("displace@S1:role=obj1,dx=0.03,dy=0.22,at=1",), "S1", "the cup would be moved into the bucket"),
    (
        PUT_ON,
        ("unreachable:role=obj1,distance=1.1",),
        "S1",
        "along the line from the robot base through the cup, the table ends 1.00 m from the base",
    ),
]


@pytest.mark.parametrize(
    ("action", "faults", "state", "message"),
    ONSET_REFUSALS,
    ids=[" + ".join(f) for _, f, _, _ in ONSET_REFUSALS],
)
def test_a_fault_the_onset_cannot_make_stops_the_run_there(
    action: Path, faults: tuple[str, ...], state: str, message: str
) -> None:
    events: list = []
    with pytest.raises(FaultNotMade) as caught:
        run_files(action, faults=list(faults), listener=events.append)
    err = caught.value
    assert err.fault == faults[-1] and message in err.reason, err.reason
    assert err.state == state and err.time is not None
    assert (
        str(err)
        == f"fault {faults[-1]!r} cannot be made at its onset in {state} ({err.time:.2f} s): {err.reason}"
    )
    last = events[-1]
    assert last.kind is EventKind.FAULT and last.data["phase"] == "not_made", "the reason is the last event"
    assert (last.data["fault"], last.data["reason"], last.state, last.time) == (
        err.fault,
        err.reason,
        state,
        err.time,
    )
    assert not any(e.kind in (EventKind.FAILURE, EventKind.END) for e in events), "the run stopped there"


# --- a trigger that never came, in a run that succeeded ---------------------------------------------------


@pytest.mark.parametrize(
    ("fault", "message"),
    [
        ("knock@S3:when=R5:T", "R5 r(obj1,place) never became T once S3 was entered"),
        # S4's ungrasp reaches S5, the last state: its move(home) plays out there, never in S4.
        ("knock@S4:at=2", "S4's primitive 2 (move(home)) never started"),
        ("knock@S3:at=1,after=30", "the run ended 3.08 s after its trigger, before after=30 s"),
    ],
)
def test_a_fault_whose_trigger_never_came_fails_a_run_that_succeeded(fault: str, message: str) -> None:
    events: list = []
    with pytest.raises(FaultNotMade) as caught:
        run_files(PUT_ON, faults=[fault], listener=events.append)
    err = caught.value
    assert err.never and message in err.reason, err.reason
    assert str(err) == f"fault {fault!r} was never made, in a run that succeeded: {err.reason}"
    end = next(e for e in events if e.kind is EventKind.END)
    assert end.data["success"] and events[-1].data == {
        **events[-1].data,
        "phase": "not_made",
        "reason": err.reason,
    }


def test_a_sensor_fault_whose_trigger_never_came_is_found_without_physics_too() -> None:
    machine = compile_file(PUT_ON)
    world, faults = inject(
        ScriptedWorld.nominal(machine, durations=0.2), ["stuck@S3:row=R1,when=R5:T"], machine
    )
    assert execute(machine, world, hooks=faults).success
    with pytest.raises(FaultNotMade, match="R5 r\\(obj1,place\\) never became T once S3 was entered"):
        check_made(faults)


def test_a_run_that_fails_before_a_fault_sets_in_is_its_failure_not_an_error() -> None:
    result = run_files(PUT_ON, faults=["stall@S2", "knock@S4:role=obj2"], retry=0)
    assert result.outcome.failure.kind is FailureKind.POSTCONDITION and result.outcome.state == "S2"
    knock = result.faults[1]
    assert knock.onset is None and knock.not_made == "", "never reached: nothing to make, nothing claimed"


# --- the same in a user's own tests, and in a generated suite ---------------------------------------------


@pytest.mark.parametrize(
    ("fault", "traced"),
    [("knock:role=place", False), ("block@S3:role=place,how=obstacle", True), ("knock@S3:when=R5:T", True)],
)
def test_secrun_testing_raises_rather_than_reporting_a_silent_success(
    fault: str, traced: bool, tmp_path: Path
) -> None:
    trace = tmp_path / "run.jsonl"
    with pytest.raises(SecrunError) as caught:
        run_action(PUT_ON, inject=[fault], trace=trace)
    assert isinstance(caught.value, FaultNotMade) and caught.value.fault == fault
    assert trace.exists() is traced, "a fault the scene cannot make begins no trace"
    if traced:
        last = list(read_trace(trace))[-1]
        assert (last["event"], last["phase"], last["reason"]) == ("fault", "not_made", caught.value.reason)


def test_the_secrun_run_fixture_raises_for_a_fault_not_made(secrun_run) -> None:  # noqa: ANN001 (the fixture)
    with pytest.raises(FaultNotMade, match="no grip to give way"):
        secrun_run(str(PUT_ON), inject=["slip@S1:after=0.3"])


def test_a_case_that_cannot_be_made_counts_as_not_made_in_a_suite() -> None:
    fault = "block@S2:role=obj1,at=0"
    observed = run_case(str(PUT_ON), None, None, fault)
    assert "no room for an obstacle" in observed.not_made and observed.state == "S2"
    expected = Expected(FailureKind.POSTCONDITION, "S2", 4)
    case = Case("put_on", "change", "block", "S2", 4, fault, Status.DETECTABLE, expected, "an obstacle")
    assert judge(case, observed) is Verdict.NOT_MADE
