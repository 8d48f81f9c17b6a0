"""The fault catalogue: how faults are written and triggered, and what each does to a real simulation.

Triggers and sensor faults are tested on scripted worlds (no physics: exact timing); each physical fault in
MuJoCo, on the state of the simulation it changes (a knocked object leaves the table, a pinned one stays
put) and on what it leaves behind when it clears (model arrays restored). The diagnosis each produces in
every action is the generated suite's (tests/runs/test_suite.py).
"""

from __future__ import annotations

import math

import mujoco
import numpy as np
import pytest

from secrun.exceptions import FaultError
from secrun.fsm import EventKind, FailureKind, Hook, compile_file, execute
from secrun.paths import ACTIONS
from secrun.runs.action import run_files
from secrun.sim.faults import FAULTS, Phase, SensedWorld, build_fault, describe_catalogue, inject, parse_fault
from secrun.sim.fixtures import OBSTACLE_PARKING
from secrun.spec import RelationValue, Role
from secrun.testing import ScriptedWorld

N, T, A = RelationValue.N, RelationValue.T, RelationValue.A
PUT_ON = ACTIONS / "put_on.yaml"
MACHINE = compile_file(PUT_ON)


# --- writing faults -----------------------------------------------------------------------------------


def test_a_fault_is_name_state_and_key_values() -> None:
    spec = parse_fault(" knock@s3:role=obj2, speed=1.5 ")
    assert (spec.name, spec.state, spec.params) == ("knock", "S3", (("role", "obj2"), ("speed", "1.5")))
    fault = build_fault(spec, MACHINE)
    assert fault.role is Role.OBJ2 and fault.speed == 1.5 and fault.trigger.state == "S3"
    assert fault.params == {"role": "obj2", "speed": 1.5, "direction": "up", "toward": None, "push": 0.02}


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("kick@S3", "no fault named 'kick'; known: block, delay, displace, flicker"),
        ("knock@S9", "put_on has no state S9; its states are S1, S2, S3, S4, S5"),
        ("knock@top", "'top' is not a state; write @S1, @S2"),
        ("knock:rol=obj2", "knock has no parameter 'rol'; valid: after, at, direction, lasts, push, role"),
        ("knock:role=obj3", "role: 'obj3' is not one of tool, obj1, obj2, place"),
        ("knock:speed=fast", "speed: could not convert string to float"),
        ("knock:speed=nan", "speed: 'nan' is not a finite number"),
        ("knock:speed=-1", "speed and push must be positive"),
        ("knock:direction=sideways", "direction: 'sideways' is not one of up, down, +x"),
        ("knock:direction=toward", "give toward=ROLE exactly with direction=toward"),
        ("flicker:p=0.5", "flicker needs row=..."),
        ("flicker:row=R7", "row: 'R7' is not a relation: write R1..R6 or a pair"),
        ("flicker:row=R1,p=2", "need 0 <= p <= 1"),
        ("stuck:row=R1,when=R1", "when needs ROW:VALUE, e.g. when=R1:T"),
        ("stuck:row=R1,when=R1:X", "when: 'X' is not one of N, T, A"),
        ("displace:at=2", "at names a primitive of a state; add @STATE"),
        ("displace@S1:at=9", "S1 has no primitive '9'; its outputs are 0: open, 1: move(above_obj1)"),
        ("displace@S1:at=wave", "S1 has no primitive 'wave'"),
        ("stall:lasts=forever", "lasts (seconds or run, state, retry)"),
        ("stall:after=-1", "after -1 is negative"),
        ("stall:what=arm,what=hand", "a key is given twice"),
        ("stall:what", "'what' is not key=value"),
        ("@S1", "write NAME[@STATE][:key=value,...]"),
    ],
)
def test_a_bad_fault_names_the_bad_part_and_the_choices(text: str, message: str) -> None:
    with pytest.raises(FaultError) as caught:
        build_fault(text, MACHINE)
    assert message in str(caught.value), str(caught.value)
    assert str(caught.value).startswith(f"fault {text!r}: "), "the message quotes the fault as written"


def test_at_takes_a_label_or_an_index() -> None:
    assert build_fault("displace@S1:at=move(grasp_obj1)", MACHINE).trigger.at == 2
    assert build_fault("displace@S1:at=2", MACHINE).trigger.at == 2


def test_every_fault_is_documented() -> None:
    catalogue = describe_catalogue()
    assert [entry["name"] for entry in catalogue] == sorted(FAULTS)
    for entry in catalogue:
        assert len(entry["summary"]) > 20, entry["name"]
        for parameter in entry["parameters"]:
            assert parameter["doc"], f"{entry['name']}.{parameter['name']} says nothing"


def test_a_fault_of_the_simulation_is_refused_by_a_scripted_world() -> None:
    with pytest.raises(FaultError, match="knock acts on the simulation, and this world has none"):
        inject(ScriptedWorld.nominal(MACHINE), ["knock"], MACHINE)


# --- triggers and sensor faults, on scripted worlds -------------------------------------------------------


class _Onsets(Hook):
    def __init__(self) -> None:
        self.records: list[dict] = []

    def on_event(self, event) -> None:  # noqa: ANN001 (an Event)
        if event.kind is EventKind.FAULT:
            relations = "".join("-" if v is None else v.value for v in event.relations)
            self.records.append(
                {"time": event.time, "state": event.state, "relations": relations, **event.data}
            )


def _scripted(*faults: str, retry: int = 0, **kwargs: object):  # noqa: ANN202 (outcome, onsets, faults)
    world, bound = inject(ScriptedWorld.nominal(MACHINE, durations=0.2, **kwargs), list(faults), MACHINE)
    onsets = _Onsets()
    outcome = execute(MACHINE, world, hooks=[onsets, *bound], retry=retry)
    return outcome, onsets.records, bound


def test_a_delay_counts_from_entering_the_state() -> None:
    events: list = []
    assert execute(MACHINE, ScriptedWorld.nominal(MACHINE, durations=0.2), listener=events.append).success
    entered = {e.data["to"]: e.time for e in events if e.kind is EventKind.TRANSITION}
    outcome, onsets, (fault,) = _scripted("stuck@S3:row=R4,after=0.1")
    assert fault.onset == pytest.approx(entered["S3"] + 0.1, abs=1e-9)
    assert onsets[0]["phase"] == "onset" and onsets[0]["state"] == "S3"
    assert onsets[0]["fault"] == "stuck@S3:row=R4,after=0.1" and onsets[0]["trigger"] == "in S3, 0.1 s later"


def test_without_a_state_a_fault_starts_with_the_run_and_can_break_the_precondition() -> None:
    outcome, onsets, (fault,) = _scripted("stuck:row=R6,value=N")
    assert fault.onset == 0.0 and onsets[0]["state"] == "S1"
    assert outcome.failure.kind is FailureKind.PRECONDITION
    assert [m.label for m in outcome.failure.mismatches] == ["R6 r(obj2,place)"]


def test_when_waits_for_the_relation_change() -> None:
    # R5 becomes N when the cup leaves the table (S2 -> S3); hold R4 from that moment on.
    outcome, onsets, (fault,) = _scripted("stuck:row=R4,when=R5:N")
    changed = [e for e in onsets if e["phase"] == "onset"]
    assert changed and changed[0]["state"] == "S2" and changed[0]["relations"][4] == "N"
    assert outcome.failure.kind is FailureKind.POSTCONDITION and outcome.failure.state == "S3"
    assert [m.row for m in outcome.failure.mismatches] == [3]


def test_at_waits_for_the_primitive_to_start() -> None:
    world, (fault,) = inject(ScriptedWorld.nominal(MACHINE, durations=0.2), ["stuck@S1:row=R1,at=3"], MACHINE)
    events: list = []
    execute(MACHINE, world, listener=events.append, hooks=[fault], retry=0)
    grasp = next(e for e in events if e.kind is EventKind.PRIMITIVE_START and e.data["index"] == 3)
    assert fault.onset == pytest.approx(grasp.time, abs=1e-9), "when S1's grasp (primitive 3) starts"


@pytest.mark.parametrize(("lasts", "cleared_in"), [("0.1", "S1"), ("state", "S2"), ("run", None)])
def test_lasts_bounds_a_fault(lasts: str, cleared_in: str | None) -> None:
    outcome, onsets, (fault,) = _scripted(f"flicker@S1:row=R2,p=0,lasts={lasts}")
    clears = [e for e in onsets if e["phase"] == "clear"]
    assert outcome.success
    if cleared_in is None:
        assert clears == [] and fault.phase is Phase.OVER, "restored quietly after the end"
    else:
        assert clears[0]["state"] == cleared_in
        if lasts == "0.1":
            assert clears[0]["time"] - fault.onset == pytest.approx(0.1, abs=0.021)


def test_lasts_retry_clears_when_the_state_is_run_again() -> None:
    outcome, onsets, _ = _scripted("stuck@S1:row=R1,lasts=retry", retry=1)
    assert outcome.success and outcome.retries == 1, "held through S1's first attempt, cleared at the retry"
    assert [e["phase"] for e in onsets] == ["onset", "clear"]


def test_a_stuck_row_stalls_its_next_change_in_both_worlds() -> None:
    """One semantics: the same fault gives the same kind, state and relation without physics and in MuJoCo."""
    scripted, *_ = _scripted("stuck@S3:row=R4")
    real = run_files(PUT_ON, faults=["stuck@S3:row=R4"], retry=0).outcome
    for outcome in (scripted, real):
        assert outcome.failure.kind is FailureKind.POSTCONDITION and outcome.failure.state == "S3"
        assert [m.row for m in outcome.failure.mismatches] == [3]


@pytest.mark.parametrize(("p", "expected"), [(1.0, FailureKind.CONSTANT_VIOLATION), (0.0, None)])
def test_flicker_past_the_debounce_is_a_violation(p: float, expected: FailureKind | None) -> None:
    outcome, *_ = _scripted(f"flicker@S2:row=R6,p={p}")
    assert (outcome.failure.kind if outcome.failure else None) is expected


class _Flips(Hook):
    """Counts the samples a sensor fault changed (what the machine read against what the world showed)."""

    def __init__(self, world: SensedWorld) -> None:
        self.world, self.flipped, self.samples = world, 0, 0

    def on_start(self, execution) -> None:  # noqa: ANN001
        self.execution = execution

    def after_tick(self) -> None:
        if self.execution.raw is not None:
            self.samples += 1
            self.flipped += self.execution.raw != self.world.inner.sense()


@pytest.mark.parametrize("seed", range(5))
def test_flicker_shorter_than_the_debounce_is_no_alarm(seed: int) -> None:
    burst = MACHINE.debounce - 1
    world, faults = inject(
        ScriptedWorld.nominal(MACHINE, durations=0.2),
        [f"flicker:row=R{r + 1},p=0.3,burst={burst},gap=1" for r in MACHINE.watched],
        MACHINE,
        seed=seed,
    )
    assert isinstance(world, SensedWorld)
    flips = _Flips(world)
    assert execute(MACHINE, world, hooks=[*faults, flips]).success
    assert flips.flipped > flips.samples / 4, f"the flicker flipped only {flips.flipped} of {flips.samples}"


def test_a_delay_within_the_settle_window_is_tolerated_and_beyond_it_is_not() -> None:
    within = int(MACHINE.settle / 0.02) - 2
    beyond = int((MACHINE.settle + 1.0) / 0.02)
    assert _scripted(f"delay@S2:row=R5,ticks={within}")[0].success
    late = _scripted(f"delay@S2:row=R5,ticks={beyond}")[0]
    assert late.failure.kind is FailureKind.POSTCONDITION and late.failure.state == "S2"


# --- physical faults in MuJoCo ---------------------------------------------------------------------------


class _Watch(Hook):
    """Records the world after every tick: positions of the bound objects, the TCP, and the fault phases."""

    def __init__(self) -> None:
        self.rows: list[dict] = []

    def on_start(self, execution) -> None:  # noqa: ANN001
        self.execution = execution

    def after_tick(self) -> None:
        world = getattr(self.execution.world, "inner", self.execution.world)
        data = world.data
        self.rows.append(
            {
                "t": self.execution.time,
                "state": self.execution.state,
                **{role.value: obj.position(data).copy() for role, obj in world.built.objects.items()},
                "tcp": world.built.robot.tcp_pose(data)[0].copy(),
                "q": world.built.robot.q(data).copy(),
            }
        )


def _run(path, *faults: str, retry: int = 0):  # noqa: ANN001, ANN202
    watch = _Watch()
    result = run_files(path, faults=list(faults), hooks=[watch], retry=retry)
    return result, watch.rows


def test_knock_lifts_the_object_off_the_table_and_ends() -> None:
    result, rows = _run(PUT_ON, "knock@S3:role=obj2,after=1")
    (fault,) = result.faults
    before = next(r for r in rows if r["t"] >= fault.onset)["obj2"]
    peak = max(r["obj2"][2] for r in rows if r["t"] > fault.onset)
    assert peak - before[2] > 0.03, "knocked up by more than 3 cm"
    bucket = result.world.built.objects[Role.OBJ2].body
    np.testing.assert_array_equal(result.world.data.xfrc_applied[bucket], 0.0)


def test_remove_takes_the_object_out_of_sight_and_touch() -> None:
    result, rows = _run(PUT_ON, "remove@S2:role=obj2,after=0.1")
    world = result.world
    bucket = world.built.objects[Role.OBJ2]
    assert np.linalg.norm(bucket.position(world.data)[:2]) > 10.0, "far from the scene, after the run too"
    world.sensing.reset_rays()
    assert world.sense()[5] is A, "the bucket-table row reads absent"
    assert (world.model.geom_contype[list(bucket.geoms)] != 0).all(), "contacts restored in the model"
    assert result.outcome.failure.kind is FailureKind.CONSTANT_VIOLATION
    assert result.outcome.failure.mismatches[0].observed is A, "seen absent at once, not first 'apart'"


def test_remove_for_a_while_puts_the_object_back() -> None:
    result, rows = _run(PUT_ON, "remove@S1:role=obj2,after=0.5,lasts=0.04")
    world = result.world
    bucket = world.built.objects[Role.OBJ2]
    start = rows[0]["obj2"]
    np.testing.assert_allclose(bucket.position(world.data), start, atol=0.005)
    assert (world.model.geom_contype[list(bucket.geoms)] != 0).all(), "contacts back on"


def test_displace_moves_the_stack_and_keeps_its_relations() -> None:
    """take_down's cup stands on the bucket: displacing the cup moves the bucket under it too."""
    result, rows = _run(ACTIONS / "take_down.yaml", "displace@S1:role=obj1,at=2")
    (fault,) = result.faults
    before = next(r for r in rows if r["t"] >= fault.onset - 1e-9)
    after = rows[-1]
    moved = after["obj1"][:2] - before["obj1"][:2]
    assert np.linalg.norm(moved) > 0.12, "out of the open hand's reach (it spans 15 cm)"
    np.testing.assert_allclose(after["obj2"][:2] - before["obj2"][:2], moved, atol=0.003)
    failure = result.outcome.failure
    assert failure.kind is FailureKind.POSTCONDITION and [m.row for m in failure.mismatches] == [0]
    assert "bucket" in fault.target and "cup" in fault.target


def test_slip_drops_the_held_object_and_restores_the_pads() -> None:
    world_before = run_files(PUT_ON, faults=[]).world
    pads = [world_before.model.geom(p).id for p in ("left_pad", "right_pad")]
    friction = world_before.model.geom_friction[pads, 0].copy()
    result, rows = _run(PUT_ON, "slip@S3:after=1.2")
    assert result.outcome.failure.kind is FailureKind.UNEXPECTED_CHANGE
    onset = next(r for r in rows if r["t"] >= result.faults[0].onset)
    fell = (onset["tcp"][2] - onset["obj1"][2]) - (rows[-1]["tcp"][2] - rows[-1]["obj1"][2])
    assert fell < -0.03, f"the cup slid {-fell * 1e3:.0f} mm down out of the hand"
    np.testing.assert_array_equal(result.world.model.geom_friction[pads, 0], friction)


def test_block_pin_holds_the_object_against_the_hand() -> None:
    result, rows = _run(PUT_ON, "block@S2:role=obj1,how=pin")
    (fault,) = result.faults
    pinned = [r["obj1"] for r in rows if r["t"] >= fault.onset]
    # Less than the contact margin (4 mm): against the arm's pull the cup stays on the table.
    assert np.abs(np.array(pinned) - pinned[0]).max() < 0.004
    assert result.outcome.failure.kind is FailureKind.UNEXPECTED_CHANGE
    assert [m.row for m in result.outcome.failure.mismatches] == [0], "the hand lost it"


def test_block_obstacle_stops_the_hand_above_the_object_and_parks_at_the_end() -> None:
    result, rows = _run(PUT_ON, "block@S1:role=obj1,at=2")
    world = result.world
    cup = world.built.objects[Role.OBJ1]
    lowest = min(r["tcp"][2] for r in rows if r["state"] == 0)
    # Unblocked, the TCP goes to the grasp point 2.5 cm below the cup's top.
    assert lowest > cup.top_z(world.data) + 0.01, "the hand stopped above the cup"
    obstacle = world.model.body("secrun_obstacle").mocapid[0]
    np.testing.assert_allclose(world.data.mocap_pos[obstacle], OBSTACLE_PARKING)
    assert result.outcome.failure.kind is FailureKind.POSTCONDITION


def test_unreachable_fails_the_move_before_motion() -> None:
    events: list = []
    result = run_files(PUT_ON, faults=["unreachable@S3:role=obj2"], listener=events.append, retry=0)
    failure = result.outcome.failure
    assert failure.kind is FailureKind.PRIMITIVE and failure.state == "S3"
    assert "move(above_obj2): target above_obj2 is unreachable" in failure.sentence
    entered = next(e.time for e in events if e.kind is EventKind.TRANSITION and e.data["to"] == "S3")
    assert failure.time == pytest.approx(entered), "found as S3 began, before any motion"


def test_stall_locks_the_arm_and_a_retry_after_it_clears_recovers() -> None:
    result, rows = _run(PUT_ON, "stall@S2")
    locked = np.array([r["q"] for r in rows if r["state"] == 1 and r["t"] > result.faults[0].onset + 0.05])
    assert np.abs(locked - locked[0]).max() < 2e-3, "no joint moved more than 2 mrad"
    assert result.outcome.failure.kind is FailureKind.POSTCONDITION
    recovered, _ = _run(PUT_ON, "stall@S2:lasts=retry", retry=1)
    assert recovered.outcome.success and recovered.outcome.retries == 1


def test_a_stalled_hand_is_named_as_the_ungrasp_that_could_not_open() -> None:
    result, _ = _run(PUT_ON, "stall@S4:what=hand")
    failure = result.outcome.failure
    # The root cause, not the symptom: the ungrasp could not open, so the lift after it never runs (it
    # would carry the cup off the bucket and be blamed on R4).
    assert failure.kind is FailureKind.POSTCONDITION and failure.state == "S4"
    assert [m.row for m in failure.mismatches] == [0]
    assert failure.shortfall is not None and failure.shortfall.primitive == "ungrasp"
    assert failure.sentence.startswith("In S4, ungrasp could not open the hand: "), failure.sentence
    assert "R1 r(tool,obj1) stays T (tactile), expected N" in failure.sentence
    assert min(result.world.built.robot.touch(result.world.data)) > 5.0, "still squeezing the cup"
    cup, bucket = (result.world.built.objects[r] for r in (Role.OBJ1, Role.OBJ2))
    assert cup.bottom_z(result.world.data) >= bucket.top_z(result.world.data) - 0.005, "still on the bucket"


def test_perturbations_change_the_world_and_restore_it() -> None:
    baseline = run_files(PUT_ON).world
    cup = baseline.built.objects[Role.OBJ1]
    mass = float(baseline.model.body_mass[cup.body])
    heavy = run_files(PUT_ON, faults=["mass:role=obj1,scale=1.2,lasts=1.0"])
    assert heavy.outcome.success
    assert float(heavy.world.model.body_mass[cup.body]) == pytest.approx(mass), "restored"
    noisy = run_files(PUT_ON, faults=["noise:sigma=0.001"], seed=3)
    assert noisy.outcome.success and noisy.world.ctx.pose_noise == 0.0, "restored at the end"


def test_faults_that_end_with_the_run_are_restored_quietly() -> None:
    result = run_files(PUT_ON, faults=["stall@S2", "slip@S3"], retry=0)
    model, data = result.world.model, result.world.data
    assert not any(
        data.eq_active[i] for i in range(model.neq) if model.equality(i).name.startswith("secrun_")
    )
    assert all(f.phase is Phase.OVER for f in result.faults)
    assert math.isclose(float(model.geom_friction[model.geom("left_pad").id, 0]), 1.0)


def test_fault_fixtures_change_no_nominal_run() -> None:
    """The parked obstacle, inactive pins and locks are in every scene: a run without faults is unaffected
    (every action's nominal and randomised runs in tests/runs/test_run.py succeed with them)."""
    world = run_files(PUT_ON).world
    model = world.model
    assert model.body("secrun_obstacle").mocapid[0] >= 0
    names = [model.equality(i).name for i in range(model.neq)]
    assert "secrun_pin_cup" in names and "secrun_lock_joint_a1" in names
    assert mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_GEOM, "secrun_obstacle") >= 0


def test_a_grasp_that_closes_on_nothing_is_the_same_failure_in_both_worlds() -> None:
    """Seed 002 §III case 2 on the tactile row, with or without physics: not a primitive error."""
    scripted = execute(
        MACHINE, ScriptedWorld.nominal(MACHINE, scripts={0: [[(math.inf, MACHINE.columns[0])]]})
    )
    real = run_files(PUT_ON, faults=["displace@S1:role=obj1,at=2"], retry=0).outcome
    for outcome in (scripted, real):
        failure = outcome.failure
        assert (failure.kind, failure.state) == (FailureKind.POSTCONDITION, "S1"), failure.sentence
        assert [(m.row, m.expected, m.observed) for m in failure.mismatches] == [(0, (T,), N)]
