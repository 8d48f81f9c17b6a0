"""No false success: an object that slips in the hand ends the run failed, or recovered where it should be.

A slip is injected at ten onsets through every state in which the hand carries an object, in every action
that carries one (found from the files: the hand's tactile row is T in the state, and its outputs move
before any ungrasp). Each run is judged from the physics, not from the runtime's verdict: a run that
reports success must leave the object resting where the action's last put-down move was taking it (onto
the goal, onto or into obj2, over obj2 for a cover), within the guide's placement tolerance. The default
suite runs two onsets per state; ``-m slow`` all ten.
"""

from __future__ import annotations

import functools
from pathlib import Path

import numpy as np
import pytest

from secrun.fsm import Machine, compile_file
from secrun.paths import ROOT
from secrun.runs.action import run_files
from secrun.runs.suites import profile
from secrun.sim.robot import TABLE_TOP_Z
from secrun.sim.world import MujocoWorld
from secrun.spec import Action, Move, Position, Role, Sensor, load_action

ACTIONS = ROOT / "actions"
#: What the guide allows a placement: 3 cm across, or half the object's widest extent (actions/README.md §9).
TOLERANCE = 0.03
#: How far the object's bottom may be from the surface it should rest on [m].
RESTING = 0.015


def _put_down(action: Action) -> Position | None:
    """The action's last move that sets what the hand carries down (onto, covering, inside)."""
    last = None
    for state in range(1, action.n_states):
        for primitive in action.outputs(state):
            if isinstance(primitive, Move):
                to = primitive.to
                position = action.positions.get(to) if isinstance(to, str) else to
                if position is not None and position.relation in ("onto", "covering", "inside"):
                    last = position
    return last


def _carrying_states(machine: Machine, action: Action) -> list[int]:
    """The 0-based states in which the hand holds obj1 and moves before any ungrasp."""
    out = []
    for i in range(machine.last):
        if machine.columns[i][0].value != "T":
            continue
        kinds = [p.kind for p in action.outputs(i + 1)]
        if "move" in kinds and ("ungrasp" not in kinds or kinds.index("move") < kinds.index("ungrasp")):
            out.append(i)
    return out


def where_it_should_rest(action: Action, world: MujocoWorld) -> tuple[np.ndarray, float]:
    """Where the action's last put-down leaves obj1, from the objects as they stand now: its centre's
    (x, y) and the height its bottom rests at [m]."""
    position = _put_down(action)
    assert position is not None
    data = world.data
    if position.anchor.value == "goal":
        assert world.built.goal is not None
        return np.asarray(world.built.goal, dtype=float)[:2], TABLE_TOP_Z
    anchor = world.built.objects[Role(position.anchor.value)]
    rest = {
        "onto": anchor.top_z(data),
        "covering": TABLE_TOP_Z,
        "inside": anchor.floor_z(data) if position.relation == "inside" else TABLE_TOP_Z,
    }[position.relation]
    return anchor.position(data)[:2], rest


def physically_done(action: Action, world: MujocoWorld) -> tuple[bool, str]:
    """Whether obj1 rests where the action was putting it, and how far off it is, in words."""
    obj = world.built.objects[Role.OBJ1]
    centre, rest = where_it_should_rest(action, world)
    across = float(np.hypot(*(obj.position(world.data)[:2] - centre)))
    low = abs(obj.bottom_z(world.data) - rest)
    tolerance = max(TOLERANCE, float(obj.half_size[:2].max()))
    return (
        across <= tolerance and low <= RESTING,
        f"{across * 100:.1f} cm across, {low * 100:.1f} cm off its rest",
    )


def _cases(onsets: int) -> list[tuple[Path, str, float]]:
    """(action, state, fraction of the state's nominal duration at which the slip begins)."""
    cases = []
    for path in sorted(ACTIONS.glob("*.yaml")):
        action, machine = load_action(path), compile_file(path)
        if _put_down(action) is None or machine.sensors[0] is not Sensor.TACTILE:
            continue
        for i in _carrying_states(machine, action):
            cases += [(path, machine.states[i], (k + 0.5) / onsets) for k in range(onsets)]
    return cases


@functools.cache
def _durations(path: Path) -> dict[str, float]:
    timing, machine = profile(path), compile_file(path)
    return {name: timing.duration(i) for i, name in enumerate(machine.states)}


def _check(path: Path, state: str, fraction: float) -> None:
    after = round(_durations(path)[state] * fraction, 3)
    result = run_files(path, faults=[f"slip@{state}:after={after}"])
    if result.outcome.success:
        done, off = physically_done(load_action(path), result.world)
        assert done, f"slip after {after} s: success reported with the object away from its target: {off}"


FAST = _cases(2)
SLOW = _cases(10)


@pytest.mark.parametrize("path,state,fraction", FAST, ids=[f"{p.stem}-{s}-{f:g}" for p, s, f in FAST])
def test_a_slip_ends_failed_or_with_the_object_where_it_should_be(
    path: Path, state: str, fraction: float
) -> None:
    _check(path, state, fraction)


@pytest.mark.slow
@pytest.mark.parametrize("path,state,fraction", SLOW, ids=[f"{p.stem}-{s}-{f:g}" for p, s, f in SLOW])
def test_a_slip_at_ten_onsets_never_ends_in_a_false_success(path: Path, state: str, fraction: float) -> None:
    _check(path, state, fraction)


def test_the_sweep_covers_every_carrying_action() -> None:
    assert {p.stem for p, _, _ in FAST} >= {"put_on", "take_down", "pick_place", "hide", "uncover", "put_in"}


def test_the_judge_sees_a_cup_put_down_short() -> None:
    """The physical judge itself can fail: the cup dropped 22 cm short of the goal is not done."""
    result = run_files(ACTIONS / "pick_place.yaml", faults=["slip@S3:after=0.2"])
    done, off = physically_done(load_action(ACTIONS / "pick_place.yaml"), result.world)
    assert not done, off
    nominal = run_files(ACTIONS / "pick_place.yaml")
    assert physically_done(load_action(ACTIONS / "pick_place.yaml"), nominal.world)[0]
