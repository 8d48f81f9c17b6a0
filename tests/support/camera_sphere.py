"""The camera sphere: actions run with the scene's camera placed over a sphere of directions around the scene,
and every absent (A) the camera reads checked against the physics.

Each camera looks at the middle of the scene's objects (their positions and the goal, 5 cm above the table)
from :data:`DIRECTIONS`: elevations from 5° (low, nearly level with the table) to 90° (straight above), all
round in azimuth, 1.2 to 1.6 m away, a 50° field of view. A run reads a **false A** when, at a ray check, an
object reads absent though no other object *covers* it — its centre within that object's footprint, that
object's top above its top and its bottom below its top (judged from the bodies' boxes, not from rays).
The scenes are each shipped action's own and those of ``tests/data/vision/`` (sizes the shipped ones do
not have: a box stacked on a box of its own size, a block filling most of its cover, ...).

The tests (tests/sim/test_vision_cameras.py) run a handful of directions in CI and the whole sphere with
``-m slow``; the sweep prints the table, one row per direction and one column per scene, each cell the
false A's counted (``F`` after it when the run failed) over the seeds::

    python -m tests.support.camera_sphere [--seeds 0] [--only put_on,hide]
"""

from __future__ import annotations

import argparse
import sys
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from secrun.exceptions import SpecError
from secrun.fsm import Hook
from secrun.paths import ACTIONS
from secrun.runs.action import run_in_scene
from secrun.sim.world import MujocoWorld
from secrun.spec import Action, RelationValue, Sensor, load_action
from secrun.spec.scene import Camera, Scene, load_scene_file
from tests.support.data import VISION
from tests.support.perturbations import perturbations

#: Scenes of sizes the shipped ones do not have, each for a shipped action (its ``action:``).
EXTRA_SCENES = tuple(sorted(VISION.glob("*.yaml")))
#: The camera's vertical field of view [deg] (the robot scene's own).
FOVY = 50.0
#: How high above the table the cameras look [m].
LOOK_HEIGHT = 0.05


@dataclass(frozen=True)
class Direction:
    """Where a camera stands: seen from the scene's middle, ``elevation`` above the table and ``azimuth``
    round from the world's +x axis [deg], ``distance`` away [m]."""

    elevation: float
    azimuth: float
    distance: float

    @property
    def label(self) -> str:
        return f"el {self.elevation:g}° az {self.azimuth:g}° {self.distance:g} m"

    def camera(self, lookat: np.ndarray) -> dict[str, list[float]]:
        """The scene file's ``camera`` looking at ``lookat`` from here."""
        e, a = np.radians(self.elevation), np.radians(self.azimuth)
        unit = np.array([np.cos(e) * np.cos(a), np.cos(e) * np.sin(a), np.sin(e)])
        pos = lookat + self.distance * unit
        return {"pos": [round(float(v), 4) for v in pos], "lookat": [float(v) for v in lookat], "fovy": FOVY}


def _sphere() -> tuple[Direction, ...]:
    """36 directions: 8 azimuths at 5°, 20° and 40°, 6 at 60°, 4 at 75°, and straight above; each ring
    turned by half a step from the one below, distances 1.2, 1.4 and 1.6 m in turn."""
    rings = ((5.0, 8), (20.0, 8), (40.0, 8), (60.0, 6), (75.0, 4), (90.0, 1))
    out = []
    for k, (elevation, count) in enumerate(rings):
        for i in range(count):
            azimuth = (360.0 * (i + 0.5 * (k % 2)) / count) % 360.0
            out.append(Direction(elevation, azimuth, (1.2, 1.4, 1.6)[len(out) % 3]))
    return tuple(out)


#: The whole sphere.
DIRECTIONS = _sphere()
#: A handful for CI: straight above, low in front, low from the side, oblique from behind the robot.
FAST_DIRECTIONS = (
    Direction(90.0, 0.0, 1.2),
    Direction(5.0, 0.0, 1.4),
    Direction(5.0, 90.0, 1.2),
    Direction(40.0, 225.0, 1.6),
    Direction(60.0, 300.0, 1.2),
)


def carries_over(action: Action) -> bool:
    """The hand carries obj1 (R1 T and R5 N: in the hand, off the place) in a state where R6, r(obj2,
    place), is seen by vision and not absent: the carried object may pass over or in front of obj2. (R6
    is the one row between two roles neither the tool nor obj1; the hand hides nothing.)"""
    if action.relations.rows()[5].sensor is not Sensor.VISION:
        return False
    T, N, A = RelationValue.T, RelationValue.N, RelationValue.A
    return any(c[0] is T and c[4] is N and c[5] is not A for c in action.sec.columns())


def scenes() -> list[tuple[Path, Path]]:
    """(action, scene) of every shipped action and its default scene, then of every extra scene."""
    pairs = [(path, path.parent / "scenes" / path.name) for path in sorted(ACTIONS.glob("*.yaml"))]
    pairs += [(ACTIONS / f"{load_scene_file(s).action}.yaml", s) for s in EXTRA_SCENES]
    return pairs


def scene_label(action: Path, scene: Path) -> str:
    """The action's name for its default scene; an extra scene's file stem (it begins with the action's)."""
    return action.stem if scene.parent.name == "scenes" else scene.stem


def middle(scene: Scene) -> np.ndarray:
    """The middle of the scene's placed objects and its goal, LOOK_HEIGHT above the table [m]."""
    points = [o.pose.pos for o in scene.objects.bound().values() if o.pose is not None and o.pose.pos]
    if scene.goal is not None:
        points.append(scene.goal)
    x, y = np.mean(np.array(points, dtype=float), axis=0)
    return np.array([x, y, LOOK_HEIGHT])


def with_camera(scene: Scene, direction: Direction) -> Scene:
    return scene.model_copy(update={"camera": Camera(**direction.camera(middle(scene)))})


class FalseAbsent(Hook):
    """Counts the ray checks at which obj1 or obj2 reads absent with nothing covering it."""

    def __init__(self, world: MujocoWorld) -> None:
        self.world = world
        self.false_a = 0
        self.true_a = 0
        self.looked_past = 0
        self.looked_around = 0

    def before_tick(self) -> None:
        # After this tick's sense(), before the physics step: the state the rays were cast in.
        sensing = self.world.sensing
        visibility = sensing.visibility
        if not visibility.cast:
            return
        self.looked_past += visibility.looked_past > 0
        self.looked_around += visibility.looked_around > 0
        for role in (1, 2):
            if sensing.hidden[role]:
                covered = self._covered(role)
                self.true_a += covered
                self.false_a += not covered

    def _covered(self, role: int) -> bool:
        """Another object of the scene stands over the role's object (or over its container)."""
        objects = self.world.sensing.objects
        obj = objects[role]
        assert obj is not None
        if obj.kind == "content":
            obj = next(o for o in objects if o is not None and o.kind == "container")
        model, data = self.world.model, self.world.data
        centre, top = obj.position(data), obj.top_z(data)
        for other in objects:
            if other is None or other is obj or other.kind in ("hand", "table", "content") or not other.geoms:
                continue
            lo, hi = other.box(model, data)
            over = bool((lo[:2] <= centre[:2]).all() and (centre[:2] <= hi[:2]).all())
            if over and lo[2] < top < hi[2]:
                return True
        return False


@dataclass(frozen=True)
class Run:
    """One run: whether it succeeded (else ``failure``, its sentence), and counted over its ray checks:
    the false and the true A's read, the checks at which the carried object stood in the camera's line
    of sight to another object (``looked_past``) and those that looked at an object from around."""

    success: bool
    false_a: int = 0
    true_a: int = 0
    looked_past: int = 0
    looked_around: int = 0
    failure: str = ""


def run(action_path: Path, scene_path: Path, direction: Direction, seed: int | None = None) -> Run:
    """One run of the action in the scene with the camera at ``direction``, its false A's counted: the
    nominal scene, or the variant ``seed`` draws with the false-alarm perturbations of that seed
    (tests/support/perturbations.py: flicker, pose noise, mass and friction)."""
    action = load_action(action_path)
    faults = perturbations(action_path, seed) if seed is not None else []
    scene = with_camera(load_scene_file(scene_path), direction)
    counters: list[FalseAbsent] = []

    def watch(world: MujocoWorld) -> FalseAbsent:
        counters.append(FalseAbsent(world))
        return counters[0]

    try:
        result = run_in_scene(action, scene, seed=seed, faults=faults, on_ready=watch)
    except SpecError as error:  # the settled scene does not match the first column (as the camera sees it)
        return Run(False, failure=str(error))
    c = counters[0]
    failure = "" if result.outcome.success else result.outcome.failure.sentence
    return Run(result.outcome.success, c.false_a, c.true_a, c.looked_past, c.looked_around, failure)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument(
        "--seeds", type=int, default=0, help="perturbed variants per cell, seeds 100.. (0: the nominal run)"
    )
    parser.add_argument("--only", default="", help="comma-separated scene labels (default: every scene)")
    parser.add_argument("--fast", action="store_true", help="the CI directions only")
    args = parser.parse_args(argv)
    pairs = [(a, s) for a, s in scenes() if not args.only or scene_label(a, s) in args.only.split(",")]
    labels = [scene_label(a, s) for a, s in pairs]
    seeds: list[int | None] = list(range(100, 100 + args.seeds)) if args.seeds else [None]
    directions = FAST_DIRECTIONS if args.fast else DIRECTIONS
    width = max(len(d.label) for d in directions)
    print(f"false A per direction x scene, over {len(seeds)} run(s) each (F: a run failed)")
    print(" " * width + " | " + " | ".join(labels))
    began, totals, failures = time.perf_counter(), [0] * len(pairs), []
    for direction in directions:
        cells = []
        for k, (action, scene) in enumerate(pairs):
            runs = [run(action, scene, direction, seed) for seed in seeds]
            false_a = sum(r.false_a for r in runs)
            totals[k] += false_a
            failed = [r for r in runs if not r.success]
            failures += [f"{labels[k]}, {direction.label}: {r.failure}" for r in failed]
            cells.append(f"{false_a}{'F' if failed else ''}".rjust(len(labels[k])))
        print(direction.label.ljust(width) + " | " + " | ".join(cells), flush=True)
    print(
        "total".ljust(width)
        + " | "
        + " | ".join(str(t).rjust(len(s)) for t, s in zip(totals, labels, strict=True))
    )
    print(
        f"{len(directions)} directions x {len(pairs)} scenes x {len(seeds)} runs in "
        f"{time.perf_counter() - began:.0f} s; {len(failures)} failed runs"
    )
    for line in failures:
        print("  " + line)
    return 1 if failures or any(totals) else 0


if __name__ == "__main__":
    sys.exit(main())
