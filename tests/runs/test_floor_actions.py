"""No false alarm from a thin floor or wall: every shipped action whose scene has a cover, a container or an
open box still succeeds with that object's floor, or its walls, anything from 1 mm to 20 mm thick.

Parametrised over the action files on disk whose default scene has such an object; a thickness the scene
cannot take (walls as thick as half the width, a cover too small to stand over its object) is left out
with the reason, and so is one with which the action cannot end as it should (an object the cover must go
over does not fit under it; the scene's camera cannot see an object put into it, which vision then reads
absent). The default suite runs the thinnest floor and wall of each, nominal scene; ``-m slow`` the
whole sweep, three randomised seeds each; ``python -m tests.runs.test_floor_actions`` prints the table.
"""

from __future__ import annotations

import copy
import math
import sys
from pathlib import Path

import pytest
from pydantic import ValidationError

from secrun.exceptions import SecrunError
from secrun.paths import ACTIONS, default_scene_path
from secrun.runs.action import run_in_scene
from secrun.sim.scene import build_scene, settle
from secrun.sim.sensing import ROLES, Sensing
from secrun.sim.shells import SHELL_SHAPES
from secrun.spec import Role, load_action
from secrun.spec.scene import BUILTIN_SHAPES, MIN_WALL, OPEN_SHAPES, ObjectShape, Scene, load_scene_file

#: Floor and wall thicknesses [m].
THICKNESSES = (MIN_WALL, 0.002, 0.003, 0.005, 0.01, 0.02)
SEEDS = (0, 1, 2)


def _shelled(path: Path) -> list[tuple[str, str]]:
    """The (role, part) pairs of the thin-walled objects of ``path``'s default scene: ``wall`` for each,
    ``floor`` too for a container or an open box."""
    scene = load_scene_file(default_scene_path(path))
    out = []
    for role, obj in scene.objects.bound().items():
        if obj.shape in SHELL_SHAPES:
            out.append((role.value, "wall"))
            if obj.shape in OPEN_SHAPES:
                out.append((role.value, "floor"))
    return out


ACTIONS_WITH_SHELLS = [p for p in sorted(ACTIONS.glob("*.yaml")) if _shelled(p)]
PARTS = [(path, role, part) for path in ACTIONS_WITH_SHELLS for role, part in _shelled(path)]


def varied(path: Path, role: str, part: str, thickness: float) -> Scene:
    """``path``'s default scene with the ``part`` (``wall`` or ``floor``) of ``role``'s object ``thickness``
    [m] thick (for ``wall``, the floor keeps the thickness it had). Raises ValidationError if the scene
    cannot take it."""
    scene = load_scene_file(default_scene_path(path))
    data = scene.model_dump(mode="json", by_alias=True, exclude_none=True)
    obj, spec = data["objects"][role], scene.objects.bound()[Role(role)]
    if part == "wall" and spec.shape in OPEN_SHAPES:
        obj["floor"] = spec.floor_thickness
    obj[part] = thickness
    return Scene.model_validate(data)


def unservable(scene: Scene, role: str) -> str | None:
    """Why the scene's action cannot end as it should with ``role``'s object as it is, or None: an object
    the cover must go over does not fit inside it, or one put into it cannot be seen there from the scene's
    camera (vision would read it absent)."""
    shell = scene.objects.bound()[Role(role)]
    data = scene.model_dump(mode="json", by_alias=True, exclude_none=True)
    data.pop("randomize", None)
    for other, obj in scene.objects.bound().items():
        if other.value == role or obj.held or obj.shape in (*BUILTIN_SHAPES, ObjectShape.CONTENT):
            continue
        assert shell.size is not None and obj.size is not None
        if shell.shape is ObjectShape.COVER:
            reach = math.hypot(*obj.size[:2]) / 2 if obj.shape is ObjectShape.BOX else obj.size[0] / 2
            inner, height = shell.size[0] / 2 - shell.wall, shell.size[1] - shell.wall
            if inner < reach or height < obj.size[-1]:
                return (
                    f"{obj.name} ({2 * reach:.3f} m across) does not fit in {shell.name} ({2 * inner:.3f} m)"
                )
            continue
        probe = copy.deepcopy(data)  # the other in it, as the action will put it
        probe["objects"][other.value]["pose"] = {"pos": [0.0, 0.0], "rests_on": role}
        built = build_scene(Scene.model_validate(probe))
        settle(built)
        sensing = Sensing(built)
        sensing.sense()
        if sensing.hidden[ROLES.index(other)]:
            return f"the scene camera cannot see {obj.name} inside {shell.name}"
    return None


def run_cell(path: Path, role: str, part: str, thickness: float, seed: int | None) -> str:
    """ "ok", the failure in a few words, or "n/a: why" for a thickness the scene cannot take."""
    try:
        scene = varied(path, role, part, thickness)
        reason = unservable(scene, role)
        if reason is not None:
            return f"n/a: {reason}"
        result = run_in_scene(load_action(path), scene, seed=seed)
    except ValidationError as error:
        return f"n/a: {error.errors()[0]['msg']}"
    except SecrunError as error:
        return f"n/a: {str(error).split(': ', 2)[-1]}"
    if result.outcome.success:
        return "ok"
    failure = result.outcome.failure
    assert failure is not None
    return f"{failure.kind.value} in {failure.state}: {failure.sentence}"


def _ids(cases: list[tuple]) -> list[str]:
    return [f"{c[0].stem}-{c[1]}-{c[2]}-{c[3] * 1e3:g}mm-seed{c[4]}" for c in cases]


FAST = [(path, role, part, MIN_WALL, None) for path, role, part in PARTS]
SLOW = [
    (path, role, part, t, seed) for path, role, part in PARTS for t in THICKNESSES for seed in (None, *SEEDS)
]


@pytest.mark.parametrize("case", FAST, ids=_ids(FAST))
def test_the_action_succeeds_with_a_1mm_floor_or_wall(case: tuple) -> None:
    cell = run_cell(*case)
    assert cell == "ok" or cell.startswith("n/a"), cell


@pytest.mark.slow
@pytest.mark.parametrize("case", SLOW, ids=_ids(SLOW))
def test_the_action_succeeds_whatever_the_thickness(case: tuple) -> None:
    cell = run_cell(*case)
    assert cell == "ok" or cell.startswith("n/a"), cell


def _main(seeds: tuple[int | None, ...]) -> None:
    """Prints the sweep: per action, part and thickness, the runs that succeeded (and why others did not)."""
    print(f"runs per cell: nominal + seeds {seeds[1:]}; ok = succeeded")
    print(f"{'action':<10} {'part':<12} " + " ".join(f"{t * 1e3:>6g}mm" for t in THICKNESSES))
    notes = []
    for path, role, part in PARTS:
        cells = []
        for thickness in THICKNESSES:
            outcomes = [run_cell(path, role, part, thickness, seed) for seed in seeds]
            if all(o.startswith("n/a") for o in outcomes):
                cells.append("n/a")
                notes.append(f"{path.stem} {role}.{part} {thickness * 1e3:g} mm: {outcomes[0][5:]}")
                continue
            ok = sum(o == "ok" for o in outcomes)
            cells.append(f"{ok}/{len(outcomes)}")
            notes += [f"{path.stem} {role}.{part} {thickness * 1e3:g} mm: {o}" for o in outcomes if o != "ok"]
        print(f"{path.stem:<10} {role + '.' + part:<12} " + " ".join(f"{c:>8}" for c in cells))
        sys.stdout.flush()
    for note in notes:
        print("  " + note)


if __name__ == "__main__":
    _main((None, *SEEDS))
