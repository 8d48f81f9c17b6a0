"""Contact through floors and walls (actions/README.md §4, vision; actions/scenes/README.md, Ranges).

An object set down or dropped into a container or an open box, whose floor and walls are anything from
1 mm to 20 mm thick, touches the container only: never the table through the floor, never a neighbour
through a wall, never what stands under a cover through its top; and the physics keeps it there (it ends
resting on the floor, inside, not on the table under it). Every physics step of the fall, the bounce and
the rest is read (stricter than a run, which reads every 20 ms tick), by the vision relation a run uses
(:meth:`secrun.sim.sensing.Sensing.vision_touching`, whatever the camera sees).

The grid: container kind × thickness × drop height × object shape × mass (the lightest object a scene
allows, 100 g, the heaviest) × where it lands (the middle of the floor, against a wall). The default
suite runs its corners; ``-m slow`` runs all of it. ``python -m tests.sim.test_floors`` prints the tables.
"""

from __future__ import annotations

import math
import sys
from dataclasses import dataclass
from typing import Any

import mujoco
import numpy as np
import pytest

from secrun.sim.controller import Controller
from secrun.sim.objects import SceneObject
from secrun.sim.scene import BuiltScene, build_scene, settle
from secrun.sim.sensing import Sensing
from secrun.spec import Role, Sensor
from secrun.spec.layout import COVER_CLEARANCE
from secrun.spec.scene import MAX_MASS, MIN_MASS, MIN_WALL, Scene

R4, R5, R6 = 3, 4, 5
#: Floor and wall thicknesses [m], from the thinnest a scene allows.
THICKNESSES = (MIN_WALL, 0.002, 0.003, 0.005, 0.01, 0.02)
#: Drop heights: the object's bottom this far above where it comes to rest [m].
DROPS = (0.0, 0.025, 0.05, 0.075, 0.10)
SHAPES = ("box", "cylinder", "sphere")
#: The lightest object a scene allows, a 100 g one, the heaviest [kg].
MASSES = (MIN_MASS, 0.1, MAX_MASS)
PLACES = ("middle", "wall")
KINDS = ("open_box", "container")
#: Size of the dropped object [m] (a 4 cm cube, cylinder or ball) and of the container (12 cm wide, 6 high).
OBJECT, WIDTH, HEIGHT = 0.04, 0.12, 0.06
#: How close to a wall an object is put "against" it [m].
CLEARANCE = 0.0002
#: Physics time after the release: the fall (0.14 s from 10 cm), the bounces and the rest [s].
WATCH = 0.8

# The default suite: the corners of the grid.
FAST = [
    (kind, thickness, drop, shape, mass, place)
    for kind in KINDS
    for thickness, drop, shape, mass, place in (
        (MIN_WALL, 0.10, "box", MIN_MASS, "wall"),
        (MIN_WALL, 0.10, "sphere", MAX_MASS, "middle"),
        (MIN_WALL, 0.0, "cylinder", MAX_MASS, "wall"),
        (0.003, 0.05, "box", MAX_MASS, "wall"),
        (0.02, 0.10, "box", MAX_MASS, "middle"),
    )
]
FULL = [
    (kind, thickness, drop, shape, mass, place)
    for kind in KINDS
    for thickness in THICKNESSES
    for drop in DROPS
    for shape in SHAPES
    for mass in MASSES
    for place in PLACES
]


@dataclass
class Landing:
    """What one drop did.

    Attributes:
        through: physics steps in which vision read the object touching the table (must be 0).
        touched: the object touches the container at the end.
        ended: "floor" (held by the container, above its floor's underside), "table" (through the floor),
            or "out" (not inside).
        sink: how deep the object's lowest point went below the floor's top, at worst [m].
        rest: how deep it rests below the floor's top at the end [m].
        direct: physics steps in which MuJoCo found the object in contact with the table (the overlap of a
            hard landing on a thin floor, which vision must see through).
    """

    through: int
    touched: bool
    ended: str
    sink: float
    rest: float
    direct: int


def _solid(name: str, shape: str, mass: float, **pose: Any) -> dict[str, Any]:
    size = {"box": [OBJECT] * 3, "cylinder": [OBJECT, OBJECT], "sphere": [OBJECT]}[shape]
    return {
        "name": name,
        "shape": shape,
        "size": size,
        "mass": mass,
        "pose": pose,
        "capabilities": ["graspable"],
    }


def _shell(kind: str, thickness: float, **pose: Any) -> dict[str, Any]:
    # A cover's inside is HEIGHT high, whatever its top's thickness.
    size = [WIDTH, WIDTH, HEIGHT] if kind == "open_box" else [WIDTH, HEIGHT + (kind == "cover") * thickness]
    shell = {"name": "bin", "shape": kind, "size": size, "wall": thickness, "mass": 0.4, "pose": pose}
    if kind != "cover":
        shell["floor"] = thickness
    return {**shell, "capabilities": ["container", "support"] if kind != "cover" else ["cover"]}


def against_wall(kind: str, thickness: float, shape: str) -> float:
    """How far from the middle along +x an upright object stands against the inner wall [m]: an open box's
    flat wall, or the nearest of a container's twelve flat wall segments (one faces +x)."""
    half = OBJECT / 2
    inner = WIDTH / 2 - thickness - CLEARANCE
    if kind == "open_box" or shape != "box":
        return inner - half
    # A square footprint reaches the segments at +-30 deg first: x cos(a) + half (|cos a| + |sin a|) <= inner.
    angles = np.radians([0.0, 30.0, 60.0])
    return float(min((inner - half * (np.cos(a) + np.sin(a))) / np.cos(a) for a in angles))


def _build(objects: dict[str, Any]) -> tuple[BuiltScene, Controller, Sensing]:
    scene = Scene.model_validate(
        {"action": "probe", "objects": {"tool": {"name": "hand", "shape": "hand"}, **objects}}
    )
    built = build_scene(scene)
    controller = settle(built)
    return built, controller, Sensing(built, sensors=(Sensor.VISION,) * 6)


def _lift(built: BuiltScene, role: Role, height: float, onto: SceneObject | None = None) -> None:
    """Raises the object ``height`` [m] (over the top of ``onto``, if given), at rest: let go, it falls."""
    model, data = built.model, built.data
    thing = built.objects[role]
    joint = model.body_jntadr[thing.body]
    adr = model.jnt_qposadr[joint]
    if onto is not None:
        data.qpos[adr : adr + 3] = [*onto.position(data)[:2], onto.top_z(data) + thing.half_size[2]]
    data.qpos[adr + 2] += height
    dof = model.jnt_dofadr[joint]
    data.qvel[dof : dof + 6] = 0.0
    mujoco.mj_forward(model, data)


def lowest(built: BuiltScene, thing: SceneObject) -> float:
    """World height of the lowest point of a one-geom box, cylinder or sphere, however turned [m]."""
    model, data = built.model, built.data
    geom = thing.geoms[0]
    centre, size = data.geom_xpos[geom][2], model.geom_size[geom]
    up = data.geom_xmat[geom].reshape(3, 3)[2]  # the world z of each of the geom's axes
    if model.geom_type[geom] == mujoco.mjtGeom.mjGEOM_SPHERE:
        return float(centre - size[0])
    if model.geom_type[geom] == mujoco.mjtGeom.mjGEOM_CYLINDER:
        return float(centre - abs(up[2]) * size[1] - size[0] * math.sqrt(max(0.0, 1.0 - up[2] ** 2)))
    return float(centre - np.abs(up) @ size)


def _watch(built: BuiltScene, controller: Controller, sensing: Sensing, each_step: Any) -> None:
    """Holds the arm at home for :data:`WATCH` seconds, calling ``each_step()`` after every physics step."""
    for _ in range(round(WATCH / controller.control_period)):
        controller.update()
        for _ in range(controller.steps_per_tick):
            mujoco.mj_step(built.model, built.data)
            each_step()


def drop(kind: str, thickness: float, height: float, shape: str, mass: float, place: str) -> Landing:
    """Sets ``shape`` (4 cm, ``mass`` kg) into a ``kind`` with floor and walls ``thickness`` [m] thick, in
    the middle or against a wall, lifts it ``height`` [m] and lets it fall; reads every step."""
    offset = 0.0 if place == "middle" else against_wall(kind, thickness, shape)
    objects = {
        "obj1": _solid("thing", shape, mass, pos=[offset, 0.0], rests_on="obj2"),
        "obj2": _shell(kind, thickness, pos=[0.55, 0.12]),
        "place": {"name": "table", "shape": "table"},
    }
    built, controller, sensing = _build(objects)
    thing, box = built.objects[Role.OBJ1], built.objects[Role.OBJ2]
    data = built.data
    _lift(built, Role.OBJ1, height)
    counts = {"through": 0, "direct": 0}
    sink = [-math.inf]

    def each_step() -> None:
        touching = sensing.vision_touching(data)
        counts["through"] += bool(touching[R5])
        contact, _ = sensing.contacts(data)
        counts["direct"] += bool(contact[1, 3])
        sink[0] = max(sink[0], box.floor_z(data) - lowest(built, thing))

    _watch(built, controller, sensing, each_step)
    bottom = lowest(built, thing)
    inside = box.holds(data, thing)
    ended = "out" if not inside else "floor" if bottom > box.bottom_z(data) else "table"
    touched = bool(sensing.vision_touching(data)[R4])
    return Landing(counts["through"], touched, ended, sink[0], box.floor_z(data) - bottom, counts["direct"])


def through_wall(kind: str, thickness: float, height: float, shape: str, mass: float) -> int:
    """Physics steps in which an object inside, against the wall, reads touching a neighbour standing outside
    against the same wall: the one inside dropped ``height`` [m] along the wall (a cover: the one outside,
    beside it). The container is the place here, so that both objects are roles."""
    inside = against_wall(kind, thickness, shape)
    outside = WIDTH / 2 + OBJECT / 2 + CLEARANCE
    if kind == "cover":  # the cover stands over the object inside; the one outside falls beside it
        objects = {
            "obj1": _solid("thing", shape, mass, pos=[0.55 + inside, 0.12]),
            "obj2": _solid("neighbour", "box", 0.1, pos=[0.55 + outside, 0.12]),
            "place": {
                **_shell(kind, thickness, pos=[-inside, 0.0], rests_on="obj1"),
                "capabilities": ["cover"],
            },
        }
        dropped = Role.OBJ2
    else:
        objects = {
            "obj1": _solid("thing", shape, mass, pos=[inside, 0.0], rests_on="place"),
            "obj2": _solid("neighbour", "box", 0.1, pos=[0.55 + outside, 0.12]),
            "place": _shell(kind, thickness, pos=[0.55, 0.12]),
        }
        dropped = Role.OBJ1
    built, controller, sensing = _build(objects)
    _lift(built, dropped, height)
    count = [0]

    def each_step() -> None:
        count[0] += bool(sensing.vision_touching(built.data)[R4])

    _watch(built, controller, sensing, each_step)
    return count[0]


def through_top(thickness: float, height: float, shape: str, mass: float) -> int:
    """Physics steps in which an object dropped ``height`` [m] onto a cover's top (``thickness`` [m]) reads
    touching the block under the cover, as close below the top's underside as a cover may stand over it."""
    block = HEIGHT - COVER_CLEARANCE
    objects = {
        "obj1": _solid("thing", shape, mass, pos=[0.55, -0.12]),
        "obj2": {**_solid("block", "box", 0.1, pos=[0.55, 0.12]), "size": [OBJECT, OBJECT, block]},
        "place": {**_shell("cover", thickness, rests_on="obj2"), "capabilities": ["cover"]},
    }
    built, controller, sensing = _build(objects)
    cover = built.objects[Role.PLACE]
    _lift(built, Role.OBJ1, height, onto=cover)
    count = [0]

    def each_step() -> None:
        count[0] += bool(sensing.vision_touching(built.data)[R4])

    _watch(built, controller, sensing, each_step)
    return count[0]


def _ids(case: tuple) -> str:
    kind, thickness, drop_, shape, mass, place = case
    return f"{kind}-{thickness * 1e3:g}mm-{drop_ * 100:g}cm-{shape}-{mass:g}kg-{place}"


def _check_landing(case: tuple) -> None:
    landing = drop(*case)
    assert landing.through == 0, f"{landing.through} steps read the table through the floor"
    assert landing.ended == "floor", (
        f"ended {landing.ended} (rests {landing.rest * 1e3:.2f} mm below the floor)"
    )
    assert landing.touched, "it rests on the floor, touching the container"


@pytest.mark.parametrize("case", FAST, ids=[_ids(c) for c in FAST])
def test_an_object_dropped_into_a_thin_floored_box_touches_the_box_only(case: tuple) -> None:
    _check_landing(case)


@pytest.mark.slow
@pytest.mark.parametrize("case", FULL, ids=[_ids(c) for c in FULL])
def test_every_drop_of_the_grid_touches_the_box_only(case: tuple) -> None:
    _check_landing(case)


WALL_FAST = [(k, MIN_WALL, h, "box", MAX_MASS) for k in (*KINDS, "cover") for h in (0.0, 0.10)]
WALL_FULL = [
    (k, t, h, s, m)
    for k in (*KINDS, "cover")
    for t in THICKNESSES
    for h in DROPS
    for s in SHAPES
    for m in MASSES
]


@pytest.mark.parametrize("case", WALL_FAST, ids=[f"{c[0]}-{c[2] * 100:g}cm" for c in WALL_FAST])
def test_objects_on_either_side_of_a_1mm_wall_do_not_touch(case: tuple) -> None:
    assert through_wall(*case) == 0


@pytest.mark.slow
@pytest.mark.parametrize(
    "case", WALL_FULL, ids=[f"{c[0]}-{c[1] * 1e3:g}mm-{c[2] * 100:g}cm-{c[3]}-{c[4]:g}kg" for c in WALL_FULL]
)
def test_no_object_touches_a_neighbour_through_any_wall_of_the_grid(case: tuple) -> None:
    assert through_wall(*case) == 0


@pytest.mark.parametrize("height", [0.0, 0.10])
def test_an_object_dropped_on_a_1mm_cover_top_does_not_touch_what_is_under_it(height: float) -> None:
    assert through_top(MIN_WALL, height, "box", MAX_MASS) == 0


def _main(parts: list[str]) -> None:
    """Prints the grid as tables: the drops, the walls, the cover top (``parts``: which; all by default)."""
    masses = ", ".join(f"{m:g}" for m in MASSES)
    for kind in KINDS if "drops" in parts else ():
        print(f"\n{kind}, per shape: physics steps reading the table through the floor, where the object")
        print(
            f"ended, deepest / resting sink under the floor's top [mm] (worst of {masses} kg, middle, wall)"
        )
        print(f"{'floor':>6} {'drop':>6} | " + " | ".join(f"{s:^22}" for s in SHAPES))
        for thickness in THICKNESSES:
            for height in DROPS:
                cells = []
                for shape in SHAPES:
                    runs = [drop(kind, thickness, height, shape, m, p) for m in MASSES for p in PLACES]
                    ended = "/".join(sorted({r.ended for r in runs}))
                    sink, rest = max(r.sink for r in runs) * 1e3, max(r.rest for r in runs) * 1e3
                    cells.append(f"{max(r.through for r in runs)} {ended:<5} {sink:4.2f} / {rest:4.2f}")
                row = " | ".join(f"{c:^22}" for c in cells)
                print(f"{thickness * 1e3:4g}mm {height * 100:4g}cm | {row}")
                sys.stdout.flush()
    print("\nwalls: physics steps reading a neighbour through the wall (worst of shapes and masses)")
    print(f"{'kind':<9} {'wall':>6} | " + " ".join(f"{h * 100:>5g}cm" for h in DROPS))
    for kind in (*KINDS, "cover") if "walls" in parts else ():
        for thickness in THICKNESSES:
            worst = [
                max(through_wall(kind, thickness, h, s, m) for s in SHAPES for m in MASSES) for h in DROPS
            ]
            print(f"{kind:<9} {thickness * 1e3:4g}mm | " + " ".join(f"{w:>7}" for w in worst))
            sys.stdout.flush()
    print(
        "\ncover top: physics steps reading the block under a cover through its top (worst of shapes, masses)"
    )
    print(f"{'top':>6} | " + " ".join(f"{h * 100:>5g}cm" for h in DROPS))
    for thickness in THICKNESSES if "top" in parts else ():
        worst = [max(through_top(thickness, h, s, m) for s in SHAPES for m in MASSES) for h in DROPS]
        print(f"{thickness * 1e3:4g}mm | " + " ".join(f"{w:>7}" for w in worst))


if __name__ == "__main__":
    _main(sys.argv[1:] or ["drops", "walls", "top"])
