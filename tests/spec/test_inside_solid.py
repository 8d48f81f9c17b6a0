"""Positions that would put the hand, a held tool's tip or what the hand carries inside a solid are refused
before the run (``inside-solid``), located at the position.

Parametrised over the files on disk. Each folder of tests/data/inside_solid/ is a small action library
(an action file beside a ``scenes/`` folder, or none: the scene's action is then the project's) whose scene
opens with ``# expect: inside-solid ACTION_FILE:LINE:COL MESSAGE-FRAGMENT``: lint of the scene, a run of
it and the build of it each refuse it. Every shipped scene and task, nominal and in the variants of many
seeds, has no such position, and the walk that foresees where the moves go agrees with where the running
primitives send them.
"""

from __future__ import annotations

import re
import shutil
from pathlib import Path

import numpy as np
import pytest

from secrun.cli import main
from secrun.exceptions import SpecError
from secrun.paths import ACTIONS, SCENES, TASKS
from secrun.primitives import ungrasp
from secrun.runs.action import prepare, run_in_scene
from secrun.sim import shells
from secrun.sim.primitives import positions
from secrun.sim.scene import build_scene, scene_action
from secrun.spec import Role, lint_file, load_action, load_scene_file
from secrun.spec import hand as spec_hand
from secrun.spec.action import Action
from secrun.spec.inside_solid import CODE, findings, scene_stage, task_problems
from secrun.spec.layout import draw, draw_goal, draw_task
from secrun.spec.robot import robot_names
from secrun.spec.solids import TOLERANCE, WALL_SEGMENTS, depth_in, pieces_of, table_piece
from secrun.spec.source import load_text
from secrun.spec.stage import top_of
from secrun.spec.task import load_task_file
from secrun.spec.task_lint import step_actions
from secrun.spec.validate import validate
from secrun.spec.working_points import Reach, walk
from tests.support.data import INSIDE_SOLID

DATA = INSIDE_SOLID
CASES = sorted(DATA.glob("*/scenes/*.yaml"))
SCENE_FILES = sorted(SCENES.glob("*.yaml"))
TASK_FILES = sorted(TASKS.glob("*.yaml"))
#: Variants checked (geometry only: no physics) per shipped scene and task: every seed a test runs.
SEEDS = range(120)
_EXPECT = re.compile(r"^# expect: inside-solid (?P<file>\S+):(?P<line>\d+):(?P<col>\d+) (?P<fragment>.+)$")


def _case(path: Path) -> tuple[Path, int, int, str]:
    """The action file a fixture's finding lies in, its line and column, and the message fragment."""
    match = _EXPECT.match(path.read_text().splitlines()[0])
    assert match, f"{path}: the first line must be '# expect: inside-solid FILE:LINE:COL FRAGMENT'"
    beside = path.parent.parent / match["file"]
    action = beside if beside.is_file() else ACTIONS / match["file"]
    return action, int(match["line"]), int(match["col"]), match["fragment"]


@pytest.mark.parametrize("path", CASES, ids=[p.parent.parent.name for p in CASES])
def test_lint_of_the_scene_finds_the_position_in_its_action(path: Path) -> None:
    action, line, col, fragment = _case(path)
    found = lint_file(path)
    assert [(f.code, Path(f.path).resolve(), f.line, f.col) for f in found] == [
        (CODE, action.resolve(), line, col)
    ], "\n".join(map(str, found))
    assert fragment in found[0].message
    assert str(path) in found[0].message, "the message names the scene the position is judged in"
    assert lint_file(action) == [] or all(f.is_warning for f in lint_file(action)), (
        "the action alone is clean"
    )


@pytest.mark.parametrize("path", CASES, ids=[p.parent.parent.name for p in CASES])
def test_a_run_of_the_scene_is_refused_before_it_starts(
    path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    action, line, col, _ = _case(path)
    assert main([str(action), "--scene", str(path)]) == 2
    err = capsys.readouterr().err
    assert f"secrun: {action}:{line}:{col}: {CODE}: " in err, err


@pytest.mark.parametrize("path", CASES, ids=[p.parent.parent.name for p in CASES])
def test_a_run_without_its_action_file_is_refused_at_the_object(path: Path) -> None:
    """As ``run_in_scene(action, load_scene_file(...))`` prepares it: the action's file is not at hand, so
    the finding is located at the scene's object (the one the position would be inside, or its anchor)."""
    action, _, _, fragment = _case(path)
    scene = load_scene_file(path)
    with pytest.raises(SpecError) as caught:
        prepare(load_action(action), scene)
    err = caught.value
    assert err.code == CODE and err.path == str(path) and fragment in err.message, str(err)
    assert scene.source is not None
    objects = {scene.source.locate(("objects", r.value)).line for r in Role if scene.objects.of(r)}
    assert err.line in objects, str(err)


def test_a_randomised_variant_inside_a_solid_is_blamed_on_its_range(tmp_path: Path) -> None:
    """The nominal bowl holds enough soup for the dip; a variant drawn 20 % smaller does not."""
    text = (SCENES / "stir.yaml").read_text()
    text = text.replace("fill: 0.65", "fill: 0.38").replace("size: [0.95, 1.05]}", "size: [0.8, 1.0]}")
    scene_path = tmp_path / "stir_scene.yaml"
    scene_path.write_text(text)
    assert lint_file(scene_path) == []
    scene, action = load_scene_file(scene_path), load_action(ACTIONS / "stir.yaml")
    failing = [
        seed
        for seed in range(30)
        if findings(
            action, scene_stage(scene, draw(scene, rng := np.random.default_rng(seed)), draw_goal(scene, rng))
        )
    ]
    assert failing and len(failing) < 30, "some variants are too shallow, not all"
    with pytest.raises(SpecError) as caught:
        prepare(action, scene, seed=failing[0])
    err = caught.value
    assert scene.source is not None
    assert (err.code, err.line) == (CODE, scene.source.locate(("randomize", "obj2")).line), str(err)
    assert "in this randomised variant of the scene, the spoon's tip would be" in err.message


@pytest.mark.parametrize("path", SCENE_FILES, ids=[p.stem for p in SCENE_FILES])
def test_no_shipped_scene_nor_its_variants_puts_a_position_in_a_solid(path: Path) -> None:
    scene = load_scene_file(path)
    action = scene_action(scene)
    assert len(list(walk(action, scene_stage(scene, draw(scene, None), draw_goal(scene, None))))) >= 2
    for seed in [None, *SEEDS]:
        rng = None if seed is None else np.random.default_rng(seed)
        # Drawn as build_scene draws them: the objects, then the goal, from one generator.
        stage = scene_stage(scene, draw(scene, rng), draw_goal(scene, rng))
        assert findings(action, stage) == [], f"seed {seed}"


@pytest.mark.parametrize("path", TASK_FILES, ids=[p.stem for p in TASK_FILES])
def test_no_shipped_task_nor_its_variants_puts_a_position_in_a_solid(path: Path) -> None:
    task = load_task_file(path)
    actions, problems = step_actions(task, path)
    assert problems == []
    specs = {name: task.object_spec(name) for name in task.names()}
    for seed in [None, *SEEDS]:
        rng = None if seed is None else np.random.default_rng(seed)
        assert task_problems(task, actions, draw_task(task, specs, rng)) == [], f"seed {seed}"


def test_cut_and_chop_press_the_cuttable_by_force_not_by_a_position() -> None:
    """A cuttable object is solid to a move (objects are rigid; only an exert presses into one): the knife's
    moves end on the cucumber's top, and one that goes 1 cm into it is refused."""
    scene = load_scene_file(SCENES / "cut.yaml")
    stage = scene_stage(scene, draw(scene, None), draw_goal(scene, None))
    on = next(r for r in walk(load_action(ACTIONS / "cut.yaml"), stage) if r.target.name == "on_obj1")
    assert on.bodies[0].points[:, 2].min() == pytest.approx(top_of(stage, "cucumber"))
    text = (ACTIONS / "cut.yaml").read_text().replace("{at: obj1}  ", "{at: obj1, height: -0.01}", 1)
    cut = validate(load_text(text, "cut.yaml"), Action)
    stage = scene_stage(scene, draw(scene, None), draw_goal(scene, None))
    (found,) = findings(cut, stage)
    assert (found.body.label, found.depth.piece.owner) == ("the knife's tip", "cucumber")


# --- the geometry ---------------------------------------------------------------------------------------


def test_how_deep_a_point_lies() -> None:
    from secrun.spec.scene import ObjectSpec

    bowl = ObjectSpec(name="bowl", shape="container", size=(0.14, 0.06), wall=0.004)
    box = ObjectSpec(name="bin", shape="open_box", size=(0.12, 0.12, 0.06), wall=0.004, floor=0.006)
    cube = ObjectSpec(name="cube", shape="box", size=(0.04, 0.04, 0.04))
    pieces = [
        table_piece(),
        *pieces_of(bowl, bowl.size, 0.5, 0.1, 0.0, 0.0),
        *pieces_of(box, box.size, 0.5, -0.1, 0.3, 0.0),
        *pieces_of(cube, cube.size, 0.6, 0.0, 0.0, 0.0),
    ]
    in_floor = depth_in(np.array([0.5, 0.1, 0.001]), pieces)
    assert in_floor is not None and in_floor.piece.name == "floor" and in_floor.up == pytest.approx(0.003)
    under_floor = depth_in(np.array([0.5, 0.1, -0.002]), pieces)
    assert under_floor is not None and under_floor.piece.owner == "table"
    assert (under_floor.top.owner, under_floor.top.name) == ("bowl", "floor")
    assert under_floor.up == pytest.approx(0.006)
    assert depth_in(np.array([0.5, 0.1, 0.004 + TOLERANCE / 2]), pieces) is None  # on the floor: not in it
    assert depth_in(np.array([0.5, 0.1, 0.03]), pieces) is None  # in the bowl, above its floor
    # In the bin's wall, turned 0.3 rad: 2 mm from its faces.
    cos, sin = np.cos(0.3), np.sin(0.3)
    wall = depth_in(np.array([0.5 + 0.058 * cos, -0.1 + 0.058 * sin, 0.03]), pieces)
    assert wall is not None and wall.piece.name == "wall" and wall.side == pytest.approx(0.002)
    # Touching a cube's side below the table top is in the table, not in the cube.
    side = depth_in(np.array([0.62, 0.0, -0.005]), pieces)
    assert side is not None and side.piece.owner == "table" and side.up == pytest.approx(0.005)
    inside = depth_in(np.array([0.6, 0.0, 0.01]), pieces)
    assert inside is not None and inside.side == pytest.approx(0.02) and inside.up == pytest.approx(0.03)


def test_a_round_wall_counts_only_outside_its_segments_polygon() -> None:
    """The builder's round wall is flat segments: near a corner the inside reaches past the inscribed circle,
    so a point there is not judged in the wall."""
    from secrun.spec.scene import ObjectSpec

    bowl = ObjectSpec(name="bowl", shape="container", size=(0.2, 0.06), wall=0.01)
    pieces = pieces_of(bowl, bowl.size, 0.0, 0.0, 0.0, 0.0)
    assert depth_in(np.array([0.092, 0.0, 0.03]), pieces) is None  # past the inner circle, at a corner
    assert depth_in(np.array([0.0995, 0.0, 0.03]), pieces) is None  # within TOLERANCE of the outer face
    wall = depth_in(np.array([0.0966, 0.0, 0.03]), pieces)  # outside the polygon wherever its corners are
    assert wall is not None and wall.piece.name == "wall" and wall.side == pytest.approx(0.0034, abs=1e-4)
    assert shells.WALL_SEGMENTS == WALL_SEGMENTS


def test_the_walk_and_the_primitives_share_one_grasp_policy() -> None:
    """The checks without physics and the primitives read the same policy numbers (the hand's geometry is
    the robot's description, checked against each model in tests/robots)."""
    assert positions.grasp_height is spec_hand.grasp_height  # one formula, its depths and clearances
    assert ungrasp.RELEASE_MARGIN is spec_hand.RELEASE_MARGIN


# --- the walk foresees where the running primitives go --------------------------------------------------


def _recording(seen: list[tuple[str, np.ndarray]]):  # noqa: ANN202
    """``positions.resolve`` that also appends each position's name and where it sends the working point."""
    resolve = positions.resolve

    def recording(position: object, ctx: positions.PrimitiveContext, label: str = "move") -> positions.Target:
        target = resolve(position, ctx, label)  # type: ignore[arg-type]
        tool = positions.held_tool(ctx)
        tip = target.rot @ positions.tool_tip_offset(ctx, tool) if tool is not None else 0.0
        seen.append((target.what, target.pos + tip))
        return target

    return recording


def _runtime_targets(path: Path, monkeypatch: pytest.MonkeyPatch) -> list[tuple[str, np.ndarray]]:
    """Each move's position and where the running primitive sends the working point (the TCP, or a held
    tool's tip), in the order the run resolves them, over a run of the shipped action in its scene."""
    seen: list[tuple[str, np.ndarray]] = []
    # The move primitive looks ``resolve`` up in the positions module on each call (it imports it lazily).
    monkeypatch.setattr(positions, "resolve", _recording(seen))
    scene = load_scene_file(path)
    result = run_in_scene(scene_action(scene), scene)
    assert result.outcome.success, result.outcome.failure
    return seen


@pytest.mark.parametrize("path", SCENE_FILES, ids=[p.stem for p in SCENE_FILES])
def test_the_walk_foresees_where_each_move_sends_the_working_point(
    path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    scene = load_scene_file(path)
    foreseen = list(walk(scene_action(scene), scene_stage(scene, draw(scene, None), draw_goal(scene, None))))
    _assert_foreseen(foreseen, _runtime_targets(path, monkeypatch))


def _assert_foreseen(foreseen: list[Reach], ran: list[tuple[str, np.ndarray]]) -> None:
    """Each foreseen move's working point is where the run sent it, in the run's order."""
    at = 0
    for reach in foreseen:
        what = reach.target.name or (reach.target.position.describe() if reach.target.position else "")
        at = next(i for i in range(at, len(ran)) if ran[i][0] == what)
        # Within a centimetre: the run's objects have settled, and a grasp holds where the pads closed;
        # where a pushed object stands only its height is foreseen.
        miss = ran[at][1] - reach.working
        assert np.linalg.norm(miss if reach.known else miss[2:]) < 0.01, (reach.target.where, ran[at][1])
        at += 1


@pytest.mark.parametrize("robot", robot_names())
def test_the_walk_grasps_as_deep_as_the_container_the_object_goes_into(
    robot: str, monkeypatch: pytest.MonkeyPatch
) -> None:
    """put_in on every hand: a short-fingered hand grasps the cube higher so that its palm clears the bin's
    rim; the walk foresees that grasp (and the put-down after it) as the run makes it."""
    scene = load_scene_file(SCENES / "put_in.yaml").run_by(robot)
    stage = scene_stage(scene, draw(scene, None), draw_goal(scene, None))
    foreseen = list(walk(scene_action(scene), stage))
    ran: list[tuple[str, np.ndarray]] = []
    monkeypatch.setattr(positions, "resolve", _recording(ran))
    assert run_in_scene(scene_action(scene), scene).outcome.success
    _assert_foreseen(foreseen, ran)
    # The grasp's height exactly (the Panda's goes 6 mm higher for the bin than without it).
    (grasp,) = [r.working[2] for r in foreseen if r.target.name == "grasp_obj1"]
    assert next(pos[2] for what, pos in ran if what == "grasp_obj1") == pytest.approx(grasp, abs=0.002)


def test_the_guides_example_is_what_lint_says() -> None:
    guide = (ACTIONS / "README.md").read_text()
    section = guide.split("**Positions inside a solid are refused.**", 1)[1]
    example = " ".join(section.split("```\n", 2)[1].split())
    (finding,) = lint_file(DATA / "shallow_soup" / "scenes" / "stir.yaml")
    head, said = str(finding).split(" in the scene ", 1)
    assert example.startswith(head.replace(str(ACTIONS) + "/", "") + " in the scene scenes/shallow.yaml, ")
    assert example.endswith(said.split(", ", 1)[1]), (example, said)


def test_a_push_of_a_low_box_presses_the_pads_on_the_table_and_is_allowed(tmp_path: Path) -> None:
    """The pads may be pressed down on what is under them (the guide's 2 cm box): lint lets it run, and the
    run succeeds, its pads' ends 1 cm below the table top."""
    (tmp_path / "scenes").mkdir()
    shutil.copy(ACTIONS / "push.yaml", tmp_path)
    text = (SCENES / "push.yaml").read_text().replace("size: [0.05, 0.05, 0.05]", "size: [0.02, 0.02, 0.02]")
    (tmp_path / "scenes" / "push.yaml").write_text(text)
    assert lint_file(tmp_path / "scenes" / "push.yaml") == []
    scene = load_scene_file(tmp_path / "scenes" / "push.yaml")
    stage = scene_stage(scene, draw(scene, None), draw_goal(scene, None))
    pads = [b for r in walk(scene_action(scene), stage) for b in r.bodies if b.label == "the pads"]
    assert min(b.points[:, 2].min() for b in pads) == pytest.approx(-0.01)
    assert run_in_scene(scene_action(scene), scene).outcome.success


def test_the_liquid_surface_is_where_the_builder_fills_it(tmp_path: Path) -> None:
    """The walk's content surface is the built content's top, whatever the container's floor is."""
    text = (SCENES / "stir.yaml").read_text().replace("wall: 0.004", "wall: 0.004\n    floor: 0.008")
    (tmp_path / "stir_scene.yaml").write_text(text)
    scene = load_scene_file(tmp_path / "stir_scene.yaml")
    built = build_scene(scene, scene_action(scene))
    stage = scene_stage(scene, built.placements, built.goal)
    soup = built.objects[Role.OBJ1]
    assert top_of(stage, soup.name) == pytest.approx(soup.top_z(built.data), abs=1e-9)
