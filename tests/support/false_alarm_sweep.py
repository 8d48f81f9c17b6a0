"""The false-alarm sweep: every action, many seeds, the scene's camera anywhere on the sphere and its
containers' walls and floors of any thickness — and not one failure.

Each run is seed S of an action in its default scene (the randomised variant ``--seed S`` draws, with
tests/support/perturbations.py's perturbations of that seed: flicker on every watched row, 1 mm of pose noise,
masses and frictions ±20 %), with the camera at direction ``(7 S) mod 36`` of the camera sphere
(tests/support/camera_sphere.py: 5° to 90° elevation, all round) and every wall and floor of the scene's
covers, containers and open boxes set to thickness ``S mod 7`` of 1, 2, 3, 5, 8, 12 and 20 mm, their insides
kept (a grasped cover's walls only thinner; see ``with_thickness``): over 36 seeds every direction comes once,
and every thickness with it several times. Each run must succeed and read no false A (an object absent with
nothing over it, judged from the bodies). Prints one row per action::

    python -m tests.support.false_alarm_sweep [--seeds 50] [--only put_in,stir]
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

from secrun.exceptions import SpecError
from secrun.paths import ACTIONS
from secrun.runs.action import run_in_scene
from secrun.sim.world import MujocoWorld
from secrun.spec import Capability, load_action
from secrun.spec.scene import ObjectShape, Scene, load_scene_file
from tests.support.camera_sphere import DIRECTIONS, FalseAbsent, with_camera
from tests.support.perturbations import perturbations

#: Wall and floor thicknesses [m], from the least the scenes allow to a thick tray.
THICKNESSES = (0.001, 0.002, 0.003, 0.005, 0.008, 0.012, 0.020)
#: The shapes whose walls (and floors) a scene sets.
SHELLS = (ObjectShape.COVER, ObjectShape.CONTAINER, ObjectShape.OPEN_BOX)


def with_thickness(scene: Scene, thickness: float) -> Scene:
    """``scene`` with every shell's walls and floor (a cover's top) ``thickness`` thick, its inside kept:
    the shell grows or shrinks outward, so what it holds or covers fits as the scene meant (thinning a
    cover's walls inward instead would leave a 3 cm block no room under a 12 mm-walled cover, a true
    contact, not a false alarm). A shell the hand grasps keeps its outer size, the grip being the scene's
    design: its walls only get thinner."""
    objects = scene.objects
    updates = {}
    for role, obj in objects.bound().items():
        if obj.shape not in SHELLS:
            continue
        floored = obj.shape is not ObjectShape.COVER
        bottom = obj.floor_thickness if floored else obj.wall  # a cover's top is as thick as its walls
        if Capability.GRASPABLE in obj.offers():
            t = min(thickness, obj.wall)
            change: dict[str, object] = {"wall": t}
            if floored:
                change["floor"] = min(thickness, bottom)
        else:
            grow = 2 * (thickness - obj.wall)
            *across, height = obj.size
            size = (*(a + grow for a in across), height + thickness - bottom)
            change = {"wall": thickness, "size": size}
            if floored:
                change["floor"] = thickness
        updates[role.value] = obj.model_copy(update=change)
    return scene.model_copy(update={"objects": objects.model_copy(update=updates)}) if updates else scene


def shells(scene: Scene) -> bool:
    return any(obj.shape in SHELLS for obj in scene.objects.bound().values())


def run(path: Path, seed: int) -> tuple[bool, int, str, str]:
    """(success, false A's, what varied, the failure) of seed ``seed`` of the action at ``path``."""
    action = load_action(path)
    scene = load_scene_file(path.parent / "scenes" / path.name)
    direction = DIRECTIONS[(7 * seed) % len(DIRECTIONS)]
    thickness = THICKNESSES[seed % len(THICKNESSES)]
    varied = direction.label + (f", walls {thickness * 1000:g} mm" if shells(scene) else "")
    scene = with_camera(with_thickness(scene, thickness), direction)
    counters: list[FalseAbsent] = []

    def watch(world: MujocoWorld) -> FalseAbsent:
        counters.append(FalseAbsent(world))
        return counters[0]

    try:
        result = run_in_scene(action, scene, seed=seed, faults=perturbations(path, seed), on_ready=watch)
    except SpecError as error:
        return False, 0, varied, str(error)
    failure = "" if result.outcome.success else result.outcome.failure.sentence
    return result.outcome.success, counters[0].false_a, varied, failure


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--seeds", type=int, default=50, help="seeds 0..N-1 per action")
    parser.add_argument("--only", default="", help="comma-separated action names (default: all)")
    args = parser.parse_args(argv)
    paths = [p for p in sorted(ACTIONS.glob("*.yaml")) if not args.only or p.stem in args.only.split(",")]
    began, failed = time.perf_counter(), []
    print(f"{'action':<12} {'runs':>5} {'failed':>7} {'false A':>8}  walls")
    for path in paths:
        runs = [run(path, seed) for seed in range(args.seeds)]
        bad = [(seed, r) for seed, r in enumerate(runs) if not r[0] or r[1]]
        failed += [f"{path.stem} seed {seed} ({r[2]}): {r[3] or f'{r[1]} false A'}" for seed, r in bad]
        walls = "varied" if shells(load_scene_file(path.parent / "scenes" / path.name)) else "-"
        false_a = sum(r[1] for r in runs)
        print(
            f"{path.stem:<12} {len(runs):>5} {sum(not r[0] for r in runs):>7} {false_a:>8}  {walls}",
            flush=True,
        )
    print(
        f"{len(paths)} actions x {args.seeds} seeds in {time.perf_counter() - began:.0f} s; "
        f"{len(failed)} bad runs"
    )
    for line in failed:
        print("  " + line)
    return 1 if failed else 0


if __name__ == "__main__":
    raise SystemExit(main())
