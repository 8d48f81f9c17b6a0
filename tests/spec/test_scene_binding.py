"""Positions the scene cannot give are caught before the run: a move relative to the goal in a scene that
defines none, a move relative to a role the scene leaves unbound.

Each is a located error in the scene file naming the positions, the states that move to them and, when the
action's file is at hand, their lines there; the run stops with exit 2 before MuJoCo builds anything.
"""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from secrun.cli import main
from secrun.exceptions import SceneError, SpecError, SpecErrors
from secrun.paths import ACTIONS, SCENES
from secrun.sim.scene import build_scene
from secrun.spec import (
    Action,
    Scene,
    check_binding,
    load_action,
    load_file,
    load_scene_file,
    load_scene_for,
    load_text,
    validate,
)
from tests.support.data import INVALID_SCENES

NO_GOAL = INVALID_SCENES / "error_no_goal.yaml"


def _without_goal(stem: str, tmp_path: Path) -> Path:
    """The default scene of ``stem`` with its goal (and the goal's randomisation) taken out."""
    text = (SCENES / f"{stem}.yaml").read_text()
    text = re.sub(r"^ *goal: .*\n", "", text, flags=re.MULTILINE)
    path = tmp_path / f"{stem}.yaml"
    path.write_text(text)
    return path


@pytest.mark.parametrize(
    ("stem", "positions"),
    [
        ("pick_place", ["above_goal (states.S3[0]", "onto_goal (states.S3[1]"]),  # onto: goal
        (
            "push",
            ["approach (states.S1[1]", "pre_push (states.S1[2]", "contact (states.S1[3]"],
        ),  # toward: goal
    ],
)
def test_moves_relative_to_a_missing_goal_are_a_located_error(
    stem: str, positions: list[str], tmp_path: Path
) -> None:
    scene = _without_goal(stem, tmp_path)
    action_path = ACTIONS / f"{stem}.yaml"
    with pytest.raises(SpecError) as caught:
        load_scene_for(scene, load_action(action_path), load_file(action_path))
    err = caught.value
    assert not isinstance(err, SpecErrors), str(err)
    assert (err.code, err.line, err.col) == ("no-goal", 3, 1), str(err)
    assert err.message.startswith(f"the scene defines no goal, but {stem} moves to ")
    for position in positions:
        assert position in err.message
    assert f"{action_path}:" in err.message, "it says where in the action the goal is needed"
    assert "add `goal: [x, y]`" in err.message


def test_an_inline_position_relative_to_the_goal_is_named_as_written(tmp_path: Path) -> None:
    text = (ACTIONS / "pick_place.yaml").read_text().replace("{move: onto_goal}", "{move: {onto: goal}}")
    action = load_text(text, tmp_path / "pick_place.yaml")
    scene = load_scene_file(NO_GOAL)
    (problem,) = check_binding(scene, validate(action, Action), action)
    assert "above_goal (states.S3[0]" in str(problem) and "{onto goal} (states.S3[1]" in str(problem)


def test_the_run_stops_before_physics(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    def no_physics(*args: object, **kwargs: object) -> None:
        raise AssertionError("the scene was built: the missing goal should have stopped the run before")

    monkeypatch.setattr("secrun.runs.action.build_scene", no_physics)
    assert main([str(ACTIONS / "pick_place.yaml"), "--scene", str(NO_GOAL)]) == 2
    (line,) = capsys.readouterr().err.splitlines()
    assert line.startswith(f"secrun: {NO_GOAL}:3:1: no-goal: the scene defines no goal, but pick_place moves")


def test_the_builder_checks_it_too() -> None:
    """API users (``build_scene``, ``run_files``, the pytest plugin) meet the same error."""
    scene = load_scene_file(NO_GOAL)
    with pytest.raises(SpecError, match="no-goal"):
        build_scene(scene, load_action(ACTIONS / "pick_place.yaml"))


def test_an_unbound_role_names_the_moves_relative_to_it() -> None:
    scene = load_scene_file(INVALID_SCENES / "error_unbound_role.yaml")
    (problem,) = check_binding(scene, load_action(ACTIONS / "put_on.yaml"))
    assert problem.code == "unbound-role"
    assert "put_on moves relative to it: to above_obj2 (states.S3[0]) and onto_obj2 (states.S3[1])" in str(
        problem
    )


def test_every_binding_problem_is_raised_at_once(tmp_path: Path) -> None:
    text = NO_GOAL.read_text().replace("capabilities: [graspable]", "capabilities: [support]")
    (tmp_path / "pick_place.yaml").write_text(text)
    with pytest.raises(SpecErrors) as caught:
        build_scene(load_scene_file(tmp_path / "pick_place.yaml"), load_action(ACTIONS / "pick_place.yaml"))
    assert [e.code for e in caught.value.errors] == ["no-goal", "missing-capability"]


def test_a_scene_built_in_code_gets_the_first_problem_by_key_path() -> None:
    scene = Scene.model_validate(load_scene_file(NO_GOAL).model_dump(by_alias=True, exclude_none=True))
    with pytest.raises(SceneError, match=r"scene goal: no-goal: the scene defines no goal"):
        build_scene(scene, load_action(ACTIONS / "pick_place.yaml"))
