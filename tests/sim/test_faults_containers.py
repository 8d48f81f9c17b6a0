"""Faults on a container act on what it contains or carries: a cube in an open box, a cup on a bucket, the
soup in a bowl go where the box, the bucket, the bowl goes — displaced by the same offset, taken out of the
scene with it, pushed by it in a knock. What it holds is read from the scene as sensed at the fault's
onset, not from the scene file: a cube put into a box during the run goes with it, one taken out does not.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from secrun.fsm import Hook
from secrun.paths import ACTIONS
from secrun.runs.action import RunResult, run_files
from secrun.spec import RelationValue, Role
from tests.support.data import TAKE_OUT

A = RelationValue.A
TAKE_DOWN = ACTIONS / "take_down.yaml"
STIR = ACTIONS / "stir.yaml"
PUT_IN = ACTIONS / "put_in.yaml"


class _Poses(Hook):
    """Each bound object's body position after every tick, and whether obj2 holds obj1 then."""

    def __init__(self) -> None:
        self.rows: list[dict] = []

    def on_start(self, execution) -> None:  # noqa: ANN001 (an Execution)
        self.execution = execution

    def after_tick(self) -> None:
        world = getattr(self.execution.world, "inner", self.execution.world)
        objects, data = world.built.objects, world.data
        row = {"t": self.execution.time, **{r.value: data.xpos[o.body].copy() for r, o in objects.items()}}
        if Role.OBJ1 in objects and Role.OBJ2 in objects:
            row["inside"] = bool(objects[Role.OBJ2].holds(data, objects[Role.OBJ1]))
        self.rows.append(row)

    def around(self, onset: float, later: float) -> tuple[dict, dict]:
        """The rows at ``onset`` and ``later`` seconds after it."""
        before = next(r for r in self.rows if r["t"] >= onset - 1e-9)
        after = next(r for r in self.rows if r["t"] >= onset + later - 1e-9)
        return before, after


def _run(action: Path, fault: str) -> tuple[RunResult, _Poses]:
    poses = _Poses()
    result = run_files(action, faults=[fault], hooks=[poses], retry=0)
    assert result.faults[0].onset is not None, f"{fault} was made"
    return result, poses


@pytest.mark.parametrize(
    ("action", "fault", "carried"),
    [
        (TAKE_OUT, "displace@S1:role=obj2,at=1", "obj1"),  # the cube in the open box
        (TAKE_DOWN, "displace@S1:role=obj2,at=1", "obj1"),  # the cup on the bucket
        (STIR, "displace@S1:role=obj2,at=0", "obj1"),  # the soup in the bowl
    ],
)
def test_a_displaced_container_moves_what_it_holds_by_the_same_offset(
    action: Path, fault: str, carried: str
) -> None:
    result, poses = _run(action, fault)
    before, after = poses.around(result.faults[0].onset, 0.05)
    shift = after["obj2"] - before["obj2"]
    assert np.linalg.norm(shift[:2]) > 0.08, "moved out of the way"
    np.testing.assert_allclose(after[carried] - before[carried], shift, atol=0.002)
    if "inside" in after:
        assert after["inside"] == before["inside"], "what was in it is still in it"


def test_a_removed_open_box_takes_the_cube_in_it_out_of_the_scene() -> None:
    result, _ = _run(TAKE_OUT, "remove@S1:role=obj2,after=0.5")
    world = result.world
    for role in (Role.OBJ1, Role.OBJ2):
        assert np.linalg.norm(world.built.objects[role].position(world.data)[:2]) > 10.0, role
    world.sensing.reset_rays()
    relations = world.sense()
    assert (relations[3], relations[4], relations[5]) == (A, A, A), "the cube is gone with the bin"
    assert result.faults[0].target == "bin and cube (obj2), taken out of the scene"


@pytest.mark.parametrize(("action", "carried"), [(TAKE_DOWN, "cup"), (STIR, "soup")])
def test_a_removed_support_or_bowl_takes_what_it_carries(action: Path, carried: str) -> None:
    result, _ = _run(action, "remove@S1:role=obj2,after=0.3")
    world = result.world
    for role in (Role.OBJ1, Role.OBJ2):
        assert np.linalg.norm(world.data.xpos[world.built.objects[role].body][:2]) > 10.0, role
    assert carried in result.faults[0].target


@pytest.mark.parametrize("direction", ["up", "+x"])
def test_a_knocked_open_box_pushes_the_cube_in_it_along(direction: str) -> None:
    speed = 1.0 if direction == "up" else 0.5
    result, poses = _run(TAKE_OUT, f"knock@S1:role=obj2,direction={direction},speed={speed},after=0.3")
    fault = result.faults[0]
    assert "carrying the cube" in fault.target
    axis = 2 if direction == "up" else 0
    before = poses.around(fault.onset, 0.0)[0]
    flight = [r for r in poses.rows if fault.onset <= r["t"] <= fault.onset + 0.3]
    box = max(r["obj2"][axis] for r in flight) - before["obj2"][axis]
    cube = max(r["obj1"][axis] for r in flight) - before["obj1"][axis]
    assert box > 0.004, f"the push moved the box {box * 1e3:.1f} mm"
    assert cube == pytest.approx(box, abs=0.005), "the floor and walls push the cube with it"
    assert all(r["inside"] for r in flight), "the cube stays in the box"
    # The push is sized for the box with its load: the velocity change is the one asked for.
    model = result.world.model
    load = sum(
        float(model.body_subtreemass[result.world.built.objects[r].body]) for r in (Role.OBJ1, Role.OBJ2)
    )
    force = load * (speed / 0.02 + (9.81 if direction == "up" else 0.0))
    assert f"{force:.1f} N" in fault.target


def test_a_knocked_liquid_knocks_its_bowl() -> None:
    result, poses = _run(STIR, "knock@S1:role=obj1,after=0.3")
    assert result.faults[0].target.startswith("bowl (with the soup) (obj2)")
    before = poses.around(result.faults[0].onset, 0.0)[0]
    assert max(r["obj2"][2] for r in poses.rows) - before["obj2"][2] > 0.02, "the bowl flew up"


@pytest.mark.parametrize(
    ("action", "inside"),
    [
        (PUT_IN, True),  # the cube was put into the bin during the run: the scene file has it on the table
        (TAKE_OUT, False),  # the cube was taken out: the scene file has it in the bin
    ],
)
def test_what_a_container_holds_is_what_is_in_it_at_onset_not_in_the_scene_file(
    action: Path, inside: bool
) -> None:
    # In the last state the hand goes home: the bin is displaced under what it holds then.
    result, poses = _run(action, "displace@S5:role=obj2,after=0.3")
    before, after = poses.around(result.faults[0].onset, 0.05)
    shift = after["obj2"] - before["obj2"]
    assert before["inside"] is inside and after["inside"] is inside
    moved = np.linalg.norm(after["obj1"] - before["obj1"])
    if inside:
        np.testing.assert_allclose(after["obj1"] - before["obj1"], shift, atol=0.002)
        assert result.faults[0].target.startswith("bin and cube moved")
    else:
        assert moved < 0.002, "left where it was put down"
        assert result.faults[0].target.startswith("bin moved")
    assert result.outcome.success, "the relations hold: nothing the chain watches changed"
