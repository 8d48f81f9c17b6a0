"""The scene file: which real objects play an action's roles, where they stand, and how they may vary.

A scene binds each role of one action to an object (docs/design.md, scenes)::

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
``held`` object that is not the tool, ...) are :func:`secrun.spec.scene_checks.check_scene`'s, each located
in the file.

An object's ``name`` names its MuJoCo body and geoms (and ``<name>_free``, ``<name>_wall_0``, ...), so it
must not be a name the robot scene already uses (``gripper``, ``base``, ``link_3``, ``table``, ...): the
scene builder, which knows the robot's model, rejects one with a located ``reserved-name`` error.
"""

from __future__ import annotations

from enum import Enum
from pathlib import Path
from typing import Annotated, ClassVar

from pydantic import Field

from secrun.exceptions import SceneError, SecrunError, raise_all
from secrun.spec.base import FileModel, Model
from secrun.spec.robot import DEFAULT_ROBOT
from secrun.spec.source import load_file
from secrun.spec.validate import validate
from secrun.spec.vocabulary import Capability, Role

_NAME = r"^[a-z][a-z0-9_]*$"

# What the simulation can carry (1 ms steps, objects' contacts with a 5 ms time constant: sim/bodies.py).
#: The smallest extent of an object [m]: contacts sink up to 2.3 mm on a hard landing, so a thinner part
#: all but passes through what it meets.
MIN_LENGTH = 0.005
#: The largest extent [m]: more than the workspace the reach check allows (0.3 m by 0.7 m) holds.
MAX_LENGTH = 1.0
#: The thinnest wall or floor [m]: an object dropped 10 cm into a box so thin may overlap the floor for a few
#: milliseconds, and comes to rest on it; vision never reads it touching the table through it
#: (tests/sim/test_floors.py).
MIN_WALL = 0.001
#: The lightest object [kg]: a 0.5 g box slips from under a 4 N poke, 1 g holds; 5 g leaves a margin.
MIN_MASS = 0.005
#: The heaviest [kg]: the LWR IV's payload is 7 kg; an object it only pushes or leaves may weigh more.
MAX_MASS = 20.0
#: Sliding friction [-]: from PTFE on steel (about 0.05) to soft rubber on rubber (up to about 3).
MIN_FRICTION, MAX_FRICTION = 0.05, 3.0
#: How far a randomised variant may move an object [m], turn it [deg], and scale it [-].
MAX_SHIFT, MAX_TURN, MIN_SCALE, MAX_SCALE = 0.3, 180.0, 0.5, 2.0
#: How far from the robot's base anything in a scene may be [m] (the table top is 1.3 m by 1.2 m).
MAX_COORDINATE = 2.0

Length = Annotated[float, Field(ge=MIN_LENGTH, le=MAX_LENGTH)]
Unit = Annotated[float, Field(ge=0.0, le=1.0)]
Coordinate = Annotated[float, Field(ge=-MAX_COORDINATE, le=MAX_COORDINATE)]
Shift = Annotated[float, Field(ge=-MAX_SHIFT, le=MAX_SHIFT)]
Turn = Annotated[float, Field(ge=-MAX_TURN, le=MAX_TURN)]
Scale = Annotated[float, Field(ge=MIN_SCALE, le=MAX_SCALE)]
Wall = Annotated[float, Field(ge=MIN_WALL, le=0.05)]


class ObjectShape(str, Enum):
    """What an object is built from."""

    BOX = "box"
    CYLINDER = "cylinder"
    SPHERE = "sphere"
    COVER = "cover"
    """A hollow cylinder closed at the top and open at the bottom (an upturned bucket), thin walls."""
    CONTAINER = "container"
    """A hollow cylinder closed at the bottom and open at the top (a bowl, a bucket), thin walls."""
    OPEN_BOX = "open_box"
    """A box open at the top (a tray, a bin): four walls and a floor, each its own thickness."""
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
    ObjectShape.OPEN_BOX: 3,
}
SIZE_WORDS: dict[ObjectShape, str] = {
    ObjectShape.BOX: "[x, y, z]",
    ObjectShape.CYLINDER: "[diameter, height]",
    ObjectShape.SPHERE: "[diameter]",
    ObjectShape.COVER: "[diameter, height]",
    ObjectShape.CONTAINER: "[diameter, height]",
    ObjectShape.OPEN_BOX: "[x, y, z]",
}
#: Shapes with an inside an object can be put into: a container, an open box.
OPEN_SHAPES = (ObjectShape.CONTAINER, ObjectShape.OPEN_BOX)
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

    pos: tuple[Coordinate, Coordinate] = Field(
        (0.0, 0.0),
        description="world x, y of its centre [m]; with `rests_on`, the offset from that object's centre",
    )
    yaw: float = Field(0.0, ge=-360.0, le=360.0, description="turn about the vertical [deg]")
    rests_on: Role | None = Field(
        None,
        description="rests on top of this role's object (inside a container or open box: on its floor; "
        "a cover: stands over it on the table)",
    )


class ObjectSpec(Model):
    """A real object bound to a role."""

    name: str = Field(pattern=_NAME, description="its name (also the MuJoCo body name)")
    shape: ObjectShape
    size: tuple[Length, ...] | None = Field(
        None,
        description="full extents [m]: box, open_box [x, y, z]; cylinder, cover, container [diameter, "
        "height]; sphere [diameter]",
    )
    wall: Wall = Field(0.004, description="cover, container, open_box: wall thickness [m]")
    floor: Wall | None = Field(
        None, description="container, open_box: floor thickness [m] (default: the wall's)"
    )
    pose: Pose | None = Field(None, description="where it stands (not for the hand, the table, a held tool)")
    inside: Role | None = Field(None, alias="in", description="content: the container role it fills")
    fill: float = Field(
        0.6, ge=0.05, le=1.0, description="content: the fraction of its container's inner depth it fills"
    )
    mass: float = Field(0.1, ge=MIN_MASS, le=MAX_MASS, description="[kg]")
    friction: float = Field(0.8, ge=MIN_FRICTION, le=MAX_FRICTION, description="sliding friction coefficient")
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
        0.025, ge=MIN_LENGTH, le=0.2, description="held: from the tool's top down to the pad centres [m]"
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

    @property
    def floor_thickness(self) -> float:
        """A container's or open box's floor thickness [m]: its own, or the wall's."""
        return self.floor if self.floor is not None else self.wall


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


class Variation(Model):
    """Uniform ranges a randomised scene draws from, added to (or, for size, multiplied with) the pose."""

    x: tuple[Shift, Shift] | None = Field(None, description="added to x [m]")
    y: tuple[Shift, Shift] | None = Field(None, description="added to y [m]")
    yaw: tuple[Turn, Turn] | None = Field(None, description="added to yaw [deg]")
    size: tuple[Scale, Scale] | None = Field(None, description="factor on every size value")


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

    pos: tuple[Coordinate, Coordinate, Coordinate] = Field(description="world position [m]")
    lookat: tuple[Coordinate, Coordinate, Coordinate] = Field(description="the world point it looks at [m]")
    fovy: float = Field(50.0, gt=1.0, lt=170.0, description="vertical field of view [deg]")


class RobotBase(Model):
    """Which robot runs the scene, and where its base plate stands on the table."""

    name: str = Field(
        DEFAULT_ROBOT,
        pattern=r"^[A-Za-z_][A-Za-z0-9_]*$",
        description="the robot, a folder of robots/ (`secrun robots` lists them)",
    )
    pos: tuple[Coordinate, Coordinate, Coordinate] = Field((0.0, 0.0, 0.0), description="world position [m]")
    yaw: float = Field(0.0, ge=-360.0, le=360.0, description="turn about the vertical [deg]")


class Scene(FileModel):
    """A scene file: the objects of one action, the goal point, the camera, the robot and randomisation."""

    action: str = Field(pattern=_NAME, description="the action this scene serves (its file stem)")
    description: str = Field("", description="what the scene shows, in plain words")
    objects: Objects
    goal: tuple[Coordinate, Coordinate] | None = Field(
        None, description="a point on the place, world x, y [m]"
    )
    camera: Camera | None = None
    robot: RobotBase = RobotBase()
    randomize: Randomize = Randomize()

    noun: ClassVar[str] = "scene"
    unlocated: ClassVar[type[SecrunError]] = SceneError

    def run_by(self, robot: str | None) -> Scene:
        """The scene with ``robot`` in place of the robot it names (``--robot``; None: as it is), its base
        where the file puts it; the loaded file is kept, for located errors."""
        if robot is None or robot == self.robot.name:
            return self
        out = self.model_copy(update={"robot": self.robot.model_copy(update={"name": robot})})
        out._source = self._source
        return out


def load_scene_file(path: str | Path) -> Scene:
    """Load and validate a scene file, with the checks of :func:`secrun.spec.scene_checks.check_scene`.

    Raises:
        SpecError: the one problem found, located in the file (``file:line:col: code: message``);
            :class:`secrun.exceptions.SpecErrors` for several.
    """
    # Imported here: the checks read this module's models, so a module-level import would be a cycle.
    from secrun.spec.scene_checks import check_scene

    doc = load_file(path)
    scene = validate(doc, Scene)
    scene._source = doc
    raise_all(check_scene(scene))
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
    "load_scene_file",
)
