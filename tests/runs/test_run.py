"""Every action runs to success in MuJoCo on every robot, in its default scene and in randomised variants.

Parametrised over ``actions/*.yaml`` (each with ``actions/scenes/<stem>.yaml``) and over ``robots/*/``: a new
action or a new robot gets its runs. CI runs 20 seeds per action and robot; ``-m slow`` runs 100 more. Each
run is real physics end to end: the scene is built and settled, the machine senses the relations and drives
the primitives, objects are held by friction.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from secrun.fsm import FailureKind
from secrun.paths import ACTIONS
from secrun.runs.action import default_scene_path, run_files
from secrun.spec.robot import robot_names

ACTION_FILES = sorted(ACTIONS.glob("*.yaml"))
ROBOTS = robot_names()
CI_SEEDS = range(20)
SLOW_SEEDS = range(20, 120)


def _ids(paths: list[Path]) -> list[str]:
    return [p.stem for p in paths]


def _explain(result) -> str:  # noqa: ANN001 (a RunResult)
    failure = result.outcome.failure
    return "" if failure is None else f"{failure.kind.value}: {failure.sentence}"


def test_every_action_has_a_default_scene() -> None:
    missing = [p.name for p in ACTION_FILES if not default_scene_path(p).is_file()]
    assert not missing, f"actions without actions/scenes/<stem>.yaml: {missing}"


@pytest.mark.parametrize("robot", ROBOTS)
@pytest.mark.parametrize("path", ACTION_FILES, ids=_ids(ACTION_FILES))
def test_action_succeeds_in_its_default_scene(path: Path, robot: str) -> None:
    result = run_files(path, robot=robot)
    outcome = result.outcome
    assert outcome.success, _explain(result)
    machine_states = len(outcome.visited)
    assert outcome.visited[-1] == outcome.state and machine_states >= 2
    # The chain was walked in order, one column after another, with nothing skipped.
    assert list(outcome.visited) == [f"S{i}" for i in range(1, machine_states + 1)]
    assert outcome.time > 0.5


@pytest.mark.parametrize("seed", CI_SEEDS)
@pytest.mark.parametrize("robot", ROBOTS)
@pytest.mark.parametrize("path", ACTION_FILES, ids=_ids(ACTION_FILES))
def test_action_succeeds_in_randomised_scenes(path: Path, robot: str, seed: int) -> None:
    result = run_files(path, seed=seed, robot=robot)
    assert result.outcome.success, f"{robot}, seed {seed}: {_explain(result)}"


@pytest.mark.slow
@pytest.mark.parametrize("seed", SLOW_SEEDS)
@pytest.mark.parametrize("robot", ROBOTS)
@pytest.mark.parametrize("path", ACTION_FILES, ids=_ids(ACTION_FILES))
def test_action_succeeds_in_many_randomised_scenes(path: Path, robot: str, seed: int) -> None:
    result = run_files(path, seed=seed, robot=robot)
    assert result.outcome.success, f"{robot}, seed {seed}: {_explain(result)}"


def test_same_seed_same_outcome_different_seed_different_scene() -> None:
    path = ACTIONS / "put_on.yaml"
    a, b, c = run_files(path, seed=3), run_files(path, seed=3), run_files(path, seed=4)
    assert a.outcome == b.outcome
    assert a.world.built.placements == b.world.built.placements
    assert a.world.built.placements != c.world.built.placements


def test_a_too_heavy_cup_is_a_located_failure_not_a_success(tmp_path: Path) -> None:
    """Fault injection through the scene: a 12 kg cup is more than the pads' friction can lift; the monitor
    must say which relation broke, in which state, and the run must not count as a success."""
    actions = tmp_path
    (actions / "scenes").mkdir()
    (actions / "put_on.yaml").write_text((ACTIONS / "put_on.yaml").read_text())
    scene = (ACTIONS / "scenes" / "put_on.yaml").read_text()
    assert "mass: 0.15" in scene
    (actions / "scenes" / "put_on.yaml").write_text(scene.replace("mass: 0.15", "mass: 12.0", 1))
    result = run_files(actions / "put_on.yaml")
    failure = result.outcome.failure
    assert not result.outcome.success and failure is not None
    assert failure.kind in (FailureKind.POSTCONDITION, FailureKind.UNEXPECTED_CHANGE)
    rows = {m.row for m in failure.mismatches}
    # The cup never left the table, or left the hand: R1 r(tool,obj1) or R5 r(obj1,place) names it.
    assert rows & {0, 4}, failure.sentence
    assert failure.state in ("S2", "S3") and failure.sentence
