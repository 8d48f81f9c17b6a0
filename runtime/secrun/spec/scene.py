"""The scene file: which real objects play an action's roles, where they stand, and how they may vary.

A scene binds each role of one action to an object (DESIGN.md §5)::

    action: put_on
    objects:
      tool:  {name: hand, shape: hand}                # the robot's own gripper
      obj1:  {name: cup, shape: cylinder, size: [0.05, 0.08], pose: {pos: [0.5, -0.12]}, mass: 0.15}
      obj2:  {name: bucket, shape: cylinder, size: [0.10, 0.07], pose: {pos: [0.55, 0.12]}, mass: 0.6}
      place: {name: table, shape: table}              # the robot scene's table top
    randomize: {obj1: {x: [-0.03, 0.03], yaw: [-30, 30], size: [0.9, 1.1]}}

Sizes are full extents in metres (a box ``[x, y, z]``, a cylinder, cover or container ``[diameter,
height]``, a sphere ``[diameter]``); positions are world ``[x, y]`` on the table, or offsets from the object
named by ``rests_on``; angles are in degrees. Objects stand upright on whatever is below them, so no height is
written. The checks a schema cannot express (a size with the wrong number of values for its shape, a
``held`` object that is not the tool, ...) are :func:`check_scene`'s, each located in the file.

An object's ``name`` names its MuJoCo body and geoms (and ``<name>_free``, ``<name>_wall_0``, ...), so it
must not be a name the robot scene already uses (``gripper``, ``base``, ``link_3``, ``table``, ...): the
scene builder, which knows the robot's model, rejects one with a located ``reserved-name`` error.
"""

from __future__ import annotations

from enum import Enum
from pathlib import Path
from typing import Annotated

from pydantic import Field, PrivateAttr

from secrun.exceptions import SceneError, SecrunError
from secrun.spec.base import Model
from secrun.spec.source import Document, KeyPath, dotted, load_file
from secrun.spec.validate import validate
from secrun.spec.vocabulary import Capability, Role

_NAME = r"^[a-z][a-z0-9_]*$"

Length = Annotated[float, Field(gt=0.0, le=2.0)]
Unit = Annotated[float, Field(ge=0.0, le=1.0)]


class ObjectShape(str, Enum):
    """What an object is built from."""

    BOX = "box"
    CYLINDER = "cylinder"
    SPHERE = "sphere"
    COVER = "cover"
    """A hollow cylinder closed at the top and open at the bottom (an upturned bucket), thin walls."""
    CONTAINER = "container"
    """A hollow cylinder closed at the bottom and open at the top (a bowl), thin walls."""
    CONTENT = "content"
    """A non-colliding volume inside a container (a liquid): it fills the container ``in`` it."""
    HAND = "hand"
    """The robot's own gripper (for a tool role played by the hand)."""
    TABLE = "table"
    """The robot scene's table top (for the place)."""


#: Number of values ``size`` takes for each shape that has one.
SIZE_VALUES: dict[ObjectShape, int] = {
    ObjectShape.BOX: 3,
    ObjectShape.CYLINDER: 2,
    ObjectShape.SPHERE: 1,
    ObjectShape.COVER: 2,
    ObjectShape.CONTAINER: 2,
}
SIZE_WORDS: dict[ObjectShape, str] = {
    ObjectShape.BOX: "[x, y, z]",
    ObjectShape.CYLINDER: "[diameter, height]",
    ObjectShape.SPHERE: "[diameter]",
    ObjectShape.COVER: "[diameter, height]",
    ObjectShape.CONTAINER: "[diameter, height]",
}
#: Shapes that stand for something the robot scene already has: no size, pose or mass.
BUILTIN_SHAPES = (ObjectShape.HAND, ObjectShape.TABLE)
#: The capabilities an object offers when its entry lists none.
DEFAULT_CAPABILITIES: dict[ObjectShape, tuple[Capability, ...]] = {
    ObjectShape.HAND: (Capability.HAND,),
    ObjectShape.TABLE: (Capability.SURFACE, Capability.SUPPORT),
    ObjectShape.CONTENT: (Capability.CONTENT,),
}


class Pose(Model):
    """Where an object stands: upright, its bottom on the table or on the object ``rests_on`` names."""

    pos: tuple[float, float] = Field(
        (0.0, 0.0),
        description="world x, y of its centre [m]; with `rests_on`, the offset from that object's centre",
    )
    yaw: float = Field(0.0, ge=-360.0, le=360.0, description="turn about the vertical [deg]")
    rests_on: Role | None = Field(
        None, description="rests on top of this role's object (a cover: stands over it on the table)"
    )


class ObjectSpec(Model):
    """A real object bound to a role."""

    name: str = Field(pattern=_NAME, description="its name (also the MuJoCo body name)")
    shape: ObjectShape
    size: tuple[Length, ...] | None = Field(
        None,
        description="full extents [m]: box [x, y, z]; cylinder, cover, container [diameter, height]; "
        "sphere [diameter]",
    )
    wall: float = Field(0.004, gt=0.0, le=0.05, description="cover / container: wall thickness [m]")
    pose: Pose | None = Field(None, description="where it stands (not for the hand, the table, a held tool)")
    inside: Role | None = Field(None, alias="in", description="content: the container role it fills")
    fill: Unit = Field(0.6, description="content: the fraction of its container's inner depth it fills")
    mass: float = Field(0.1, gt=0.0, le=20.0, description="[kg]")
    friction: float = Field(0.8, gt=0.0, le=3.0, description="sliding friction coefficient")
    rgba: tuple[Unit, Unit, Unit, Unit] = Field(
        (0.8, 0.3, 0.2, 1.0), description="colour, red green blue alpha"
    )
    capabilities: tuple[Capability, ...] = Field(
        (),
        description="what it offers the action's roles (graspable, support, ...); hand, table and content "
        "offer theirs by default",
    )
    held: bool = Field(False, description="tool only: in the hand from the start, gripped near its top")
    grip: float = Field(
        0.025, gt=0.0, le=0.2, description="held: from the tool's top down to the pad centres [m]"
    )
    fixed: bool = Field(False, description="static: no free joint (it cannot move)")

    def offers(self) -> tuple[Capability, ...]:
        """Its capabilities: the listed ones, else its shape's defaults."""
        return self.capabilities or DEFAULT_CAPABILITIES.get(self.shape, ())

    @property
    def inner_radius(self) -> float | None:
        """A container's or cover's inner radius [m] (None for other shapes)."""
        if self.shape in (ObjectShape.CONTAINER, ObjectShape.COVER) and self.size:
            return self.size[0] / 2 - self.wall
        return None


class Objects(Model):
    """The objects bound to the roles; a role the action leaves unused needs none."""

    tool: ObjectSpec | None = None
    obj1: ObjectSpec | None = None
    obj2: ObjectSpec | None = None
    place: ObjectSpec | None = None

    def of(self, role: Role) -> ObjectSpec | None:
        return getattr(self, role.value)

    def bound(self) -> dict[Role, ObjectSpec]:
        """The bound roles, in role order."""
        return {role: spec for role in Role if (spec := self.of(role)) is not None}


Range = tuple[float, float]


class Variation(Model):
    """Uniform ranges a randomised scene draws from, added to (or, for size, multiplied with) the pose."""

    x: Range | None = Field(None, description="added to x [m]")
    y: Range | None = Field(None, description="added to y [m]")
    yaw: Range | None = Field(None, description="added to yaw [deg]")
    size: Range | None = Field(None, description="factor on every size value")


class Randomize(Model):
    """What a seeded, randomised variant of the scene may change."""

    tool: Variation | None = None
    obj1: Variation | None = None
    obj2: Variation | None = None
    place: Variation | None = None
    goal: Variation | None = None

    def of(self, target: str) -> Variation | None:
        return getattr(self, target)


class Camera(Model):
    """The scene camera that decides what is hidden (A); default: the robot scene's ``scene_camera``."""

    pos: tuple[float, float, float] = Field(description="world position [m]")
    lookat: tuple[float, float, float] = Field(description="the world point it looks at [m]")
    fovy: float = Field(50.0, gt=1.0, lt=170.0, description="vertical field of view [deg]")


class RobotBase(Model):
    """Where the robot's base plate stands on the table."""

    pos: tuple[float, float, float] = Field((0.0, 0.0, 0.0), description="world position [m]")
    yaw: float = Field(0.0, ge=-360.0, le=360.0, description="turn about the vertical [deg]")


class Scene(Model):
    """A scene file: the objects of one action, the goal point, the camera, the robot and randomisation."""

    action: str = Field(pattern=_NAME, description="the action this scene serves (its file stem)")
    description: str = Field("", description="what the scene shows, in plain words")
    objects: Objects
    goal: tuple[float, float] | None = Field(None, description="a point on the place, world x, y [m]")
    camera: Camera | None = None
    robot: RobotBase = RobotBase()
    randomize: Randomize = Randomize()

    _source: Document | None = PrivateAttr(None)

    @property
    def source(self) -> Document | None:
        """The loaded file, for located errors (None for a scene built in code)."""
        return self._source

    def error(self, path: KeyPath, code: str, message: str, *, key: bool = False) -> SecrunError:
        """A located SpecError when the scene came from a file, else a SceneError naming the key path."""
        if self._source is not None:
            return self._source.error(path, code, message, key=key)
        return SceneError(f"scene {dotted(path)}: {code}: {message}")


def check_scene(scene: Scene) -> list[SecrunError]:
    """What the schema cannot say: sizes per shape, poses, ``rests_on`` / ``in`` / ``held`` references."""
    out: list[SecrunError] = []
    bound = scene.objects.bound()
    names: dict[str, Role] = {}
    for role, spec in bound.items():
        at = ("objects", role.value)
        if spec.name in names:
            out.append(
                scene.error(
                    (*at, "name"),
                    "duplicate-name",
                    f"{role.value} and {names[spec.name].value} are both named {spec.name!r}",
                )
            )
        names.setdefault(spec.name, role)
        out += _check_object(scene, role, spec, at, bound)
    for role in bound:
        variation = scene.randomize.of(role.value)
        spec = bound[role]
        if variation is not None and (spec.shape in BUILTIN_SHAPES or spec.held):
            out.append(
                scene.error(
                    ("randomize", role.value),
                    "not-randomisable",
                    f"randomize.{role.value}: {spec.name} ({'held' if spec.held else spec.shape.value}) "
                    "has no pose of its own to vary",
                )
            )
    for role in Role:
        if scene.randomize.of(role.value) is not None and role not in bound:
            out.append(
                scene.error(
                    ("randomize", role.value),
                    "unbound-role",
                    f"randomize.{role.value}: no object is bound to {role.value}",
                    key=True,
                )
            )
    if scene.randomize.goal is not None and scene.goal is None:
        out.append(
            scene.error(("randomize", "goal"), "no-goal", "randomize.goal: the scene has no goal", key=True)
        )
    out += _check_ranges(scene)
    return sorted(out, key=lambda e: (getattr(e, "line", 0), getattr(e, "col", 0)))


def _check_object(
    scene: Scene, role: Role, spec: ObjectSpec, at: KeyPath, bound: dict[Role, ObjectSpec]
) -> list[SecrunError]:
    out: list[SecrunError] = []
    where = dotted(at)
    shape = spec.shape
    if shape in BUILTIN_SHAPES or shape is ObjectShape.CONTENT:
        for key in ("size", "pose"):
            if getattr(spec, key) is not None:
                out.append(
                    scene.error(
                        (*at, key),
                        "not-applicable",
                        f"{where}.{key}: a {shape.value} takes no {key}",
                        key=True,
                    )
                )
    else:
        expected = SIZE_VALUES[shape]
        if spec.size is None:
            out.append(
                scene.error(at, "missing-key", f"{where}: a {shape.value} needs size {SIZE_WORDS[shape]}")
            )
        elif len(spec.size) != expected:
            out.append(
                scene.error(
                    (*at, "size"),
                    "bad-length",
                    f"{where}.size: a {shape.value} takes {expected} value(s) "
                    f"{SIZE_WORDS[shape]}, got {len(spec.size)}",
                )
            )
        if spec.pose is None and not spec.held:
            out.append(
                scene.error(
                    at,
                    "missing-key",
                    f"{where}: required key 'pose' is missing "
                    "(only the hand, the table, content and a held tool have none)",
                )
            )
    if shape is ObjectShape.HAND and role is not Role.TOOL:
        out.append(scene.error((*at, "shape"), "bad-role", f"{where}: the hand can only play the tool"))
    if shape is ObjectShape.TABLE and role is not Role.PLACE:
        out.append(scene.error((*at, "shape"), "bad-role", f"{where}: the table can only play the place"))
    if spec.held:
        if role is not Role.TOOL:
            out.append(
                scene.error((*at, "held"), "bad-role", f"{where}.held: only the tool can start in the hand")
            )
        if shape not in (ObjectShape.BOX, ObjectShape.CYLINDER):
            out.append(
                scene.error(
                    (*at, "shape"),
                    "bad-shape",
                    f"{where}: a held tool is a box or cylinder the pads grip, not a {shape.value}",
                )
            )
        if spec.pose is not None:
            out.append(
                scene.error(
                    (*at, "pose"),
                    "not-applicable",
                    f"{where}.pose: a held tool starts in the hand; it has no pose",
                    key=True,
                )
            )
    if shape is ObjectShape.CONTENT:
        container = bound.get(spec.inside) if spec.inside else None
        if spec.inside is None:
            out.append(
                scene.error(at, "missing-key", f"{where}: content needs 'in': the container role it fills")
            )
        elif container is None or container.shape is not ObjectShape.CONTAINER:
            what = "is unbound" if container is None else f"is a {container.shape.value}"
            out.append(
                scene.error(
                    (*at, "in"),
                    "bad-container",
                    f"{where}.in: {spec.inside.value} {what}; content fills a container",
                )
            )
    elif spec.inside is not None:
        out.append(
            scene.error(
                (*at, "in"), "not-applicable", f"{where}.in: only content lies in a container", key=True
            )
        )
    if spec.pose is not None and spec.pose.rests_on is not None:
        below = bound.get(spec.pose.rests_on)
        if spec.pose.rests_on is role:
            out.append(
                scene.error(
                    (*at, "pose", "rests_on"),
                    "bad-value",
                    f"{where}.pose.rests_on: an object cannot rest on itself",
                )
            )
        elif (
            below is None or below.shape in BUILTIN_SHAPES or below.shape is ObjectShape.CONTENT or below.held
        ):
            what = "is unbound" if below is None else f"is {below.name}, which has no top to rest on"
            out.append(
                scene.error(
                    (*at, "pose", "rests_on"),
                    "bad-support",
                    f"{where}.pose.rests_on: {spec.pose.rests_on.value} {what}",
                )
            )
        elif below.pose is not None and below.pose.rests_on is not None:
            out.append(
                scene.error(
                    (*at, "pose", "rests_on"),
                    "bad-support",
                    f"{where}.pose.rests_on: {spec.pose.rests_on.value} itself rests on another object; "
                    "stack at most two high",
                )
            )
    if spec.inner_radius is not None and spec.inner_radius <= 0.0:
        out.append(
            scene.error(
                (*at, "wall"),
                "bad-value",
                f"{where}.wall: {spec.wall} m walls leave no inside in a {spec.size[0]} m diameter",
            )
        )
    return out


def _check_ranges(scene: Scene) -> list[SecrunError]:
    out: list[SecrunError] = []
    for target in ("tool", "obj1", "obj2", "place", "goal"):
        variation = scene.randomize.of(target)
        if variation is None:
            continue
        for key in ("x", "y", "yaw", "size"):
            bounds = getattr(variation, key)
            if bounds is not None and bounds[0] > bounds[1]:
                out.append(
                    scene.error(
                        ("randomize", target, key),
                        "bad-range",
                        f"randomize.{target}.{key}: [{bounds[0]}, {bounds[1]}] has low > high",
                    )
                )
        if variation.size is not None and variation.size[0] <= 0.0:
            out.append(
                scene.error(
                    ("randomize", target, "size"),
                    "bad-range",
                    f"randomize.{target}.size: factors must be > 0, got {variation.size[0]}",
                )
            )
        if target == "goal" and (variation.yaw is not None or variation.size is not None):
            out.append(
                scene.error(
                    ("randomize", "goal"), "not-applicable", "randomize.goal: a point varies only in x and y"
                )
            )
    return out


def load_scene_file(path: str | Path) -> Scene:
    """Load and validate a scene file, with the checks of :func:`check_scene`.

    Raises:
        SpecError: the first problem found, located in the file (``file:line:col: code: message``).
    """
    doc = load_file(path)
    scene = validate(doc, Scene)
    scene._source = doc
    problems = check_scene(scene)
    if problems:
        raise problems[0]
    return scene


__all__ = (
    "Camera",
    "ObjectShape",
    "ObjectSpec",
    "Objects",
    "Pose",
    "Randomize",
    "RobotBase",
    "Scene",
    "Variation",
    "check_scene",
    "load_scene_file",
)
