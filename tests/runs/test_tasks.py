"""Tasks run: every task file on disk runs to success in its one world on every robot, nominal and in seeds;
step's failure names the step and ends the task.

The world persists from step to step (one model, settled once; the objects stay where a step leaves them),
and each step's start is the previous one's end in sim time. More seeds under ``-m slow``.
"""

from __future__ import annotations

from itertools import combinations
from pathlib import Path

import mujoco
import numpy as np
import pytest

from secrun.paths import TASKS
from secrun.runs.task import run_task, run_task_file, step_actions_of
from secrun.sim.contact_sensors import PADS
from secrun.sim.task_scene import build_task_world, step_view
from secrun.sim.world import MujocoWorld
from secrun.spec import Role, lint_file
from secrun.spec.robot import robot_names
from secrun.spec.task import load_task_file
from tests.support.data import ONTO_THE_BUCKET

TASK_FILES = sorted(TASKS.glob("*.yaml"))
ROBOTS = robot_names()
SEEDS = (None, 1)
SLOW_SEEDS = range(2, 8)


def _check_success(path: Path, seed: int | None, robot: str) -> None:
    result = run_task(load_task_file(path).run_by(robot), seed=seed)
    failed = result.failed
    why = f"step {failed.index} {failed.action}: {failed.outcome.failure}" if failed else "a step did not run"
    assert result.success, why
    assert [s.action for s in result.steps] == [Path(s.action).stem for s in result.task.steps]


@pytest.mark.parametrize("seed", SEEDS, ids=lambda s: f"seed{s}")
@pytest.mark.parametrize("robot", ROBOTS)
@pytest.mark.parametrize("path", TASK_FILES, ids=[p.stem for p in TASK_FILES])
def test_every_task_runs_to_success(path: Path, robot: str, seed: int | None) -> None:
    _check_success(path, seed, robot)


@pytest.mark.slow
@pytest.mark.parametrize("seed", SLOW_SEEDS, ids=lambda s: f"seed{s}")
@pytest.mark.parametrize("robot", ROBOTS)
@pytest.mark.parametrize("path", TASK_FILES, ids=[p.stem for p in TASK_FILES])
def test_every_task_runs_to_success_in_more_seeds(path: Path, robot: str, seed: int) -> None:
    _check_success(path, seed, robot)


def test_one_world_persists_through_the_steps() -> None:
    result = run_task_file(TASKS / "cup_round_trip.yaml")
    assert result.success
    world = result.world
    # One model and one state for every step: nothing was rebuilt.
    assert all(s.world.model is world.model and s.world.data is world.data for s in result.steps)
    starts, ends = zip(*result.boundaries, strict=True)
    assert starts[0] == 0.0 and all(b > a for a, b in result.boundaries)
    assert np.allclose(starts[1:], ends[:-1])  # each step starts where the one before ended
    # The roles are re-bound per step: pick_place leaves obj2 unused, so the bucket plays no role in it.
    assert result.steps[1].bindings == {"tool": "hand", "obj1": "cup", "obj2": "bucket", "place": "table"}
    assert result.steps[2].bindings == {"tool": "hand", "obj1": "cup", "place": "table"}
    # The cup stands where the last step put it: the goal of pick_place, on the table.
    cup = world.objects["cup"].position(world.data)
    goal = result.task.steps[2].goal
    assert goal is not None and np.hypot(cup[0] - goal[0], cup[1] - goal[1]) < 0.02


def test_a_failing_step_names_itself_and_ends_the_task() -> None:
    # The chain follows on and no position lies in a solid, but the goal is not on the step's place.
    result = run_task(load_task_file(ONTO_THE_BUCKET))
    assert lint_file(ONTO_THE_BUCKET) == []
    assert not result.success and len(result.steps) == 1  # put_on never ran
    failed = result.failed
    assert failed is not None and (failed.index, failed.action) == (0, "pick_place")
    failure = failed.outcome.failure
    assert failure is not None and failure.state == "S3"
    assert [m.row for m in failure.mismatches] == [4]  # obj1-place: the cup never reached the table


def test_the_guides_example_lints_and_runs(tmp_path: Path) -> None:
    guide = (TASKS / "README.md").read_text()
    example = guide.split("```yaml\n", 1)[1].split("```", 1)[0]
    (tmp_path / "tasks").mkdir()
    path = tmp_path / "tasks" / "up_and_down.yaml"
    path.write_text(example)
    assert lint_file(path) == []
    result = run_task_file(path)
    assert result.success and [s.action for s in result.steps] == ["put_on", "take_down"]


def test_every_pair_of_task_objects_has_a_contact_sensor_and_each_step_sees_its_roles() -> None:

    task = load_task_file(TASKS / "tidy_table.yaml")
    world = build_task_world(task)
    names = task.names()
    assert {frozenset(k) for k in world.contact_sensors if k[0] not in PADS} == {
        frozenset(p) for p in combinations(names, 2)
    }
    for index, action in enumerate(step_actions_of(task)):
        view = step_view(world, index, action)
        assert view.model is world.model and view.data is world.data
        bound = {role: obj.name for role, obj in view.objects.items()}
        assert bound == {r: n for r, n in task.steps[index].roles().items()}
        assert all(obj.role is role for role, obj in view.objects.items())
        for (first, second), address in view.contact_sensors.items():
            a = first if first in PADS else bound[Role(first)]
            assert address in (
                world.contact_sensors.get((a, bound[second])),
                world.contact_sensors.get((bound[second], a)),
            )


def test_an_object_an_earlier_step_moved_out_of_reach_fails_the_later_step_not_the_file() -> None:
    """Where an earlier step left an object is the run's doing: the step whose move cannot reach it fails,
    named, as a primitive failure (exit 1 from ``secrun task``), instead of the task being refused as a bad
    file. The cup is carried 0.5 m out, to x = 1.0 m on the table, between take_down and pick_place."""

    def carry_the_cup_away(index: int, world: MujocoWorld, machine: object) -> list[object]:
        if index == 2:
            cup = next(o for o in world.built.objects.values() if o.name == "cup")
            model, data = world.model, world.data
            joint = model.body_jntadr[cup.body]
            qpos, dof = model.jnt_qposadr[joint], model.jnt_dofadr[joint]
            data.qpos[qpos : qpos + 2] = (1.0, -0.12)
            data.qvel[dof : dof + 6] = 0.0
            mujoco.mj_forward(model, data)
        return []

    result = run_task_file(TASKS / "cup_round_trip.yaml", on_step=carry_the_cup_away)
    failed = result.failed
    assert failed is not None and (failed.index, failed.action) == (2, "pick_place")
    failure = failed.outcome.failure
    assert failure is not None and failure.kind.value == "primitive" and failure.state == "S1"
    assert "above_obj1 is unreachable" in failure.sentence
    assert [s.success for s in result.steps] == [True, True, False]
