"""Vision from any camera (actions/README.md §4, "Absent (A)"): A means covered, wherever the camera is.

The scene's camera is placed over a sphere of directions (tests/support/camera_sphere.py): low, oblique,
straight above, all round. A carried object passing over or in front of what a vision row sees never makes it
absent; an object the camera cannot see past something static is looked at from around before it is;
a cover put down over an object hides it from every camera; hide and uncover still read their A's. Each
absent read is checked against the bodies' boxes (is something standing over it?), not against the rays.
CI runs a handful of directions for the actions that carry something over what a vision row sees; ``-m
slow`` runs the whole sphere for every shipped action and every scene of tests/data/vision/, nominal and
with the false-alarm perturbations of one seed.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from secrun.paths import SCENES, TASKS
from secrun.report.trace import TraceWriter, task_summary
from secrun.runs.task import run_task
from secrun.sim.scene import build_scene, settle
from secrun.sim.sensing import Sensing
from secrun.sim.task_scene import TaskWorld
from secrun.sim.visibility import AROUND, AROUND_DISTANCE, AROUND_ELEVATIONS, ENCLOSE_DEPTH, VISIBLE_FRACTION
from secrun.spec import RelationValue, Scene, load_action, load_scene_file
from secrun.spec.scene import Camera
from secrun.spec.task import load_task_file
from tests.support import camera_sphere
from tests.support.camera_sphere import (
    DIRECTIONS,
    FAST_DIRECTIONS,
    Direction,
    carries_over,
    scene_label,
    scenes,
)

SCENE_PAIRS = scenes()
CARRYING = [(a, s) for a, s in SCENE_PAIRS if carries_over(load_action(a))]
STRAIGHT_ABOVE = FAST_DIRECTIONS[0]
LOW = FAST_DIRECTIONS[1]
#: CI's runs: the shipped actions that carry something over what a vision row sees, from a handful of
#: directions; the scenes of tests/data/vision/ from straight above and low.
FAST_RUNS = [
    (a, s, d) for a, s in CARRYING for d in (FAST_DIRECTIONS if s.parent == SCENES else (STRAIGHT_ABOVE, LOW))
]
#: The false-alarm perturbations' seed the slow sweep adds to each nominal run.
SLOW_SEEDS = (None, 100)
R4 = 3
#: The ray checks' period as a step senses [s]: 5 ticks of 20 ms.
RAY_PERIOD_S = 0.1


def _ids(pairs: list[tuple[Path, Path]]) -> list[str]:
    return [scene_label(a, s) for a, s in pairs]


def _check(action: Path, scene: Path, direction: Direction, seed: int | None = None) -> camera_sphere.Run:
    run = camera_sphere.run(action, scene, direction, seed)
    where = f"{scene_label(action, scene)} from {direction.label}, seed {seed}"
    assert run.success, f"{where}: {run.failure}"
    assert run.false_a == 0, f"{where}: {run.false_a} ray checks read an object absent that nothing covers"
    return run


@pytest.mark.parametrize(
    ("action", "scene", "direction"),
    FAST_RUNS,
    ids=[f"{scene_label(a, s)}-{d.label}" for a, s, d in FAST_RUNS],
)
def test_what_the_hand_carries_never_hides_what_it_passes(
    action: Path, scene: Path, direction: Direction
) -> None:
    run = _check(action, scene, direction)
    chain = load_action(action)
    if any(c[5] is RelationValue.A for c in chain.sec.columns()):
        assert run.true_a > 0, "hide and uncover read the block absent under the cover, from every camera"


def test_the_carrying_actions_are_derived_from_the_chains() -> None:
    names = {a.stem for a, s in CARRYING if s.parent == SCENES}
    assert {"put_on", "take_down", "put_in", "hide", "uncover"} <= names
    assert not names & {"pick_place", "push", "cut"}, "nothing is carried over a vision row's object there"


def test_a_carried_object_does_stand_in_the_cameras_line_of_sight_from_above() -> None:
    """The sweep is not vacuous: from straight above, the cup carried over the bucket stops rays to it."""
    run = camera_sphere.run(SCENES.parent / "put_on.yaml", SCENES / "put_on.yaml", STRAIGHT_ABOVE)
    assert run.success and run.looked_past > 0


def test_the_sphere_covers_low_oblique_and_straight_above_all_round() -> None:
    elevations = sorted({d.elevation for d in DIRECTIONS})
    assert elevations[0] <= 5.0 and elevations[-1] == 90.0 and len(DIRECTIONS) >= 26
    for elevation in elevations[:-1]:
        azimuths = sorted(d.azimuth for d in DIRECTIONS if d.elevation == elevation)
        assert np.diff([*azimuths, azimuths[0] + 360]).max() <= 90.0, f"a gap in azimuth at {elevation}°"
    assert all(1.2 <= d.distance <= 1.6 for d in DIRECTIONS)


# --- covered, occluded, stacked ------------------------------------------------------------------------


def _sensed(objects: dict, direction: Direction, action: str = "probe") -> Sensing:
    """A scene written in code, seen from ``direction`` (looking at its middle), settled, for no action."""
    raw = {
        "action": action,
        "objects": {"tool": {"name": "hand", "shape": "hand"}, "place": {"name": "table", "shape": "table"}}
        | objects,
    }
    scene = Scene.model_validate(raw)
    scene = camera_sphere.with_camera(scene, direction)
    built = build_scene(scene)
    settle(built)
    return Sensing(built, hidden_every=1)


def _box(name: str, size: float, **pose: object) -> dict:
    return {"name": name, "shape": "box", "size": [size] * 3, "pose": pose, "mass": 0.1}


@pytest.mark.parametrize("size", [0.03, 0.05, 0.08])
def test_a_box_stacked_on_a_box_of_its_size_is_seen_from_above(size: float) -> None:
    sensing = _sensed(
        {"obj1": _box("top", size, rests_on="obj2"), "obj2": _box("bottom", size, pos=[0.55, 0.05])},
        STRAIGHT_ABOVE,
    )
    values = sensing.sense()
    assert sensing.ray_blocked[sensing.ray_owner == 2].mean() > 0.5, "the camera cannot see the lower box"
    assert sensing.visibility.looked_around == 1, "so it looked from around"
    assert not sensing.hidden.any() and values[R4] is RelationValue.T, "the boxes touch, both seen"


@pytest.mark.parametrize("direction", DIRECTIONS, ids=[d.label for d in DIRECTIONS])
def test_a_cover_put_down_over_a_block_hides_it_from_every_camera(direction: Direction) -> None:
    cover = {
        "name": "cover",
        "shape": "cover",
        "size": [0.065, 0.06],
        "pose": {"rests_on": "obj2"},
        "mass": 0.1,
    }
    sensing = _sensed({"obj1": cover, "obj2": _box("block", 0.03, pos=[0.55, 0.05])}, direction)
    sensing.sense()
    assert sensing.hidden[2], "the block under the cover"
    assert not sensing.hidden[1], "the cover itself is seen"


@pytest.mark.parametrize("elevation", [5.0, 20.0])
def test_an_object_behind_another_is_not_absent(elevation: float) -> None:
    # Seen low along the row from +x, the 6 cm box stands right in front of the 4 cm one: not over it.
    objects = {"obj1": _box("front", 0.06, pos=[0.62, 0.0]), "obj2": _box("back", 0.04, pos=[0.50, 0.0])}
    sensing = _sensed(objects, Direction(elevation, 0.0, 1.4))
    sensing.sense()
    assert sensing.ray_blocked[sensing.ray_owner == 2].mean() > 0.5, "the camera cannot see the back box"
    assert sensing.visibility.looked_around == 1 and not sensing.hidden.any()


# --- tasks: every pair of objects ----------------------------------------------------------------------


def _traced_task(path: Path, task_file: Path, direction: Direction) -> tuple[bool, list[dict]]:
    task = load_task_file(task_file)
    middle = np.mean([o.pose.pos for o in task.scene.objects.values() if o.pose and o.pose.pos], axis=0)
    camera = Camera(**direction.camera(np.array([*middle, camera_sphere.LOOK_HEIGHT])))
    task = task.model_copy(update={"scene": task.scene.model_copy(update={"camera": camera})})
    writers: list[TraceWriter] = []

    def ready(world: TaskWorld):  # type: ignore[no-untyped-def]
        writers.append(TraceWriter(path, world, scene=task_file))
        return writers[0].step_hooks

    result = run_task(task, on_ready=ready)
    writers[0].summary(task_summary(result, task_file, None))
    writers[0].close()
    records = [json.loads(line) for line in path.read_text().splitlines()]
    return result.success, [r for r in records if r["event"] == "snapshot"]


def _covered_in_snapshot(objects: dict, snapshot: dict, name: str) -> bool:
    """A cover of the task (``objects``: the task scene's, by name) stands over ``name`` in the snapshot:
    its rim below the object's top, the object's centre within the cover's radius."""
    x, y, z = snapshot["poses"][name][:3]
    top = z + objects[name].size[-1] / 2
    for other, spec in objects.items():
        if spec.shape.value != "cover":
            continue
        cx, cy, cz = snapshot["poses"][other][:3]
        diameter, height = spec.size
        if np.hypot(x - cx, y - cy) < diameter / 2 and cz - height / 2 < top:
            return True
    return False


TASK_FILES = sorted(TASKS.glob("*.yaml"))


def _task_check(tmp_path: Path, task_file: Path, direction: Direction) -> list[dict]:
    success, snapshots = _traced_task(tmp_path / "task.jsonl", task_file, direction)
    assert success, f"{task_file.stem} from {direction.label}"
    objects = load_task_file(task_file).scene.objects
    for k, snapshot in enumerate(snapshots):
        # The camera's last ray check may be up to one ray period old (snapshots come at least at 20 Hz).
        recent = [s for s in snapshots[: k + 1] if s["t"] >= snapshot["t"] - RAY_PERIOD_S - 1e-9]
        for name in snapshot["absent"]:
            covered = any(_covered_in_snapshot(objects, s, name) for s in recent)
            assert covered, f"{name} absent at {snapshot['t']} s with no cover over it"
    return snapshots


@pytest.mark.parametrize("task", ["cup_round_trip", "move_the_hidden_block"])
def test_a_task_seen_from_straight_above_reads_absent_only_what_a_cover_hides(
    tmp_path: Path, task: str
) -> None:
    snapshots = _task_check(tmp_path, TASKS / f"{task}.yaml", STRAIGHT_ABOVE)
    if task == "move_the_hidden_block":
        assert snapshots[0]["absent"] == ["block"] and snapshots[-1]["absent"] == ["block"]


# --- the whole sphere (slow) ----------------------------------------------------------------------------


@pytest.mark.slow
@pytest.mark.parametrize("direction", DIRECTIONS, ids=[d.label for d in DIRECTIONS])
@pytest.mark.parametrize(("action", "scene"), SCENE_PAIRS, ids=_ids(SCENE_PAIRS))
def test_no_false_absent_over_the_camera_sphere(action: Path, scene: Path, direction: Direction) -> None:
    for seed in SLOW_SEEDS:
        _check(action, scene, direction, seed)


@pytest.mark.slow
@pytest.mark.parametrize("direction", FAST_DIRECTIONS, ids=[d.label for d in FAST_DIRECTIONS])
@pytest.mark.parametrize("task", TASK_FILES, ids=[t.stem for t in TASK_FILES])
def test_every_task_reads_absent_only_what_a_cover_hides(
    tmp_path: Path, task: Path, direction: Direction
) -> None:
    _task_check(tmp_path, task, direction)


def test_the_extra_scenes_serve_shipped_actions() -> None:
    assert camera_sphere.EXTRA_SCENES, "tests/data/vision/ holds scenes"
    for scene in camera_sphere.EXTRA_SCENES:
        action = load_scene_file(scene).action
        assert (SCENES.parent / f"{action}.yaml").is_file()
        assert scene.stem.startswith(f"{action}_"), "named after its action, as the sweep's table labels it"


def test_the_guide_says_what_the_code_does() -> None:
    text = (SCENES.parent / "README.md").read_text()
    paragraph = " ".join(text[text.index("**Absent (A)**") : text.index("**Inside.**")].split())
    (zenith, _), (high, n_high), (low, n_low) = AROUND_ELEVATIONS
    assert zenith == 90.0 and VISIBLE_FRACTION == 0.5
    assert f"from {len(AROUND)} directions around it" in paragraph
    assert f"straight above, {n_high} all round at {high:g}° and {n_low} at {low:g}° elevation" in paragraph
    assert f"rays from {AROUND_DISTANCE:g} m away" in paragraph
    assert f"more than {ENCLOSE_DEPTH * 1e3:g} mm" in paragraph
    assert f"the scene camera at {len(DIRECTIONS)} directions" in paragraph
    assert f"{len(camera_sphere.EXTRA_SCENES)} more scenes" in paragraph.replace("five", "5")
