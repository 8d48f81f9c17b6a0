"""The robot description: what secrun must know about an arm and its hand, beside the model files.

Each robot is a folder ``robots/NAME/`` holding its model (MJCF, read by MuJoCo and by Pinocchio alike), the
scene that stands it on the table, and ``robot.yaml``, the description this module reads. A hand is either
part of the arm's model (``hand:`` inline) or a model of its own, ``robots/hands/HAND/`` with its
``hand.yaml``, that the arm carries at its flange (``mount:``): arms and hands compose, and secrun attaches
the hand for MuJoCo and for Pinocchio alike. A description names the elements the runtime drives or reads
(joints, actuators, sites, sensors, bodies) and gives the numbers the model itself does not hold (joint
speed limits, the home pose, the hand's geometry as the checks without physics see it, the workspace).
Nothing else in the runtime names a robot's element or states one of its numbers: it asks
:func:`load_robot` (``tests/robots`` checks this, and checks each description against its model).

::

    name: ur5
    model: ur5.xml
    scene: scene.xml
    arm: {joints: [shoulder_pan_joint, ...], home: [0.0, -1.5708, ...], ...}
    mount: {hand: ../hands/tactile_gripper/hand.yaml, body: flange}
"""

from __future__ import annotations

from functools import cache
from pathlib import Path
from typing import ClassVar, Literal

from pydantic import Field, model_validator

from secrun.exceptions import RobotModelError, SecrunError, SpecError
from secrun.paths import ROBOTS
from secrun.spec.base import FileModel, Model
from secrun.spec.source import load_file
from secrun.spec.validate import validate

#: The robot a scene runs when it names none.
DEFAULT_ROBOT = "kuka_lwr4"
#: The description's file name inside a robot's folder.
DESCRIPTION_FILE = "robot.yaml"
#: The keyframe secrun adds to every robot's scene: the description's home pose, the hand open.
HOME_KEY = "home"

_NAME = r"^[A-Za-z_][A-Za-z0-9_]*$"
Length = float


class Reach(Model):
    """Three points along the arm that bound where the wrist can go: a pose is refused with the reason when
    the wrist would lie beyond the stretched arm or nearer the shoulder than the elbow can fold."""

    shoulder: str = Field(
        pattern=_NAME, description="the body whose origin lies on the shoulder's pitch axis"
    )
    elbow: str = Field(
        pattern=_NAME, description="the elbow joint: over its range the wrist comes nearest and farthest"
    )
    wrist: str = Field(pattern=_NAME, description="the body whose origin is the wrist centre")


class Arm(Model):
    """The arm: its joints base to flange, their actuators and speed limits, its tool frame and home pose."""

    base: str = Field(pattern=_NAME, description="the base body, a child of the world body")
    joints: tuple[str, ...] = Field(min_length=6, description="the arm joints, base to flange")
    actuators: tuple[str, ...] = Field(
        min_length=6,
        description="one joint-impedance actuator per joint, in the joints' order: MuJoCo `general` "
        "actuators with gainprm K and biasprm (0, -K, -D)",
    )
    velocity_limits: tuple[float, ...] = Field(
        description="joint speed limits [rad/s], in the joints' order (MuJoCo has none of its own)"
    )
    home: tuple[float, ...] = Field(description="the arm angles every run starts from [rad], one per joint")
    home_yaw: float = Field(
        description="the TCP's turn about the vertical at home [rad]: 0 when the finger stroke runs along "
        "world y with the TCP pointing down"
    )
    mirror: tuple[int, ...] = Field(
        (),
        description="indices of the joints whose sign is flipped, with the first joint turned by 180 deg, "
        "to mirror the arm through the first joint's axis (the IK's second start); none: no second start",
    )
    reach: Reach | None = Field(
        None,
        description="where the wrist can go, for the reason a pose is out of reach (an arm whose wrist "
        "centre is not fixed relative to the TCP has none)",
    )

    @model_validator(mode="after")
    def _per_joint(self) -> Arm:
        n = len(self.joints)
        per_joint = (
            ("actuators", self.actuators),
            ("velocity_limits", self.velocity_limits),
            ("home", self.home),
        )
        for name, values in per_joint:
            if len(values) != n:
                raise ValueError(f"{name} has {len(values)} entries, one per joint ({n}) expected")
        if any(v <= 0 for v in self.velocity_limits):
            raise ValueError("velocity_limits must be positive")
        if any(not 0 < i < n for i in self.mirror):
            raise ValueError(f"mirror holds joint indices from 1 to {n - 1}")
        return self


class Pad(Model):
    """One finger's pad: the geometry that touches a grasped object and the touch sensor on it."""

    geom: str = Field(pattern=_NAME, description="the pad's collision geom")
    touch: str = Field(pattern=_NAME, description="the touch sensor over the pad's inner face [N]")
    bodies: tuple[str, ...] = Field(min_length=1, description="the finger's bodies, the pad's among them")


class Wrist(Model):
    """The force/torque sensor between the flange and the hand."""

    site: str = Field(pattern=_NAME, description="the sensor's site; its frame is the readings' frame")
    force: str = Field(pattern=_NAME, description="the force sensor on that site [N]")
    torque: str = Field(pattern=_NAME, description="the torque sensor on that site [Nm]")


class Hand(Model):
    """A parallel-jaw hand: two fingers sliding along the TCP's y axis, a pad with a touch sensor on each."""

    kind: Literal["parallel"] = Field(description="the hand's kind; `parallel`: two opposed fingers")
    body: str = Field(
        pattern=_NAME, description="the hand's root body: its subtree is the palm, the fingers and the pads"
    )
    tcp: str = Field(
        pattern=_NAME,
        description="the tool-centre-point site, midway between the pads: z the approach direction, "
        "y the finger stroke",
    )
    fingers: tuple[str, str] = Field(description="the left and right finger slide joints [m]")
    actuator: str = Field(pattern=_NAME, description="the position servo on the opening between the pads")
    left: Pad
    right: Pad
    max_opening: Length = Field(gt=0.0, description="the widest opening between the pads [m]")
    home_opening: Length = Field(gt=0.0, description="the opening at the home keyframe [m]")
    pad_below_tcp: Length = Field(
        ge=0.0, description="how far the pads' lower ends lie below the TCP; nothing of the hand is lower [m]"
    )
    palm_above_tcp: Length = Field(
        gt=0.0,
        description="how far the palm's lower face (the lowest part of the hand beside the fingers) lies "
        "above the TCP [m]: how deep a held object hangs below it, so how deep into a container it can go",
    )
    pad_half_width: Length = Field(
        gt=0.0, description="half a pad's extent along the TCP's x axis: the fingers' half thickness [m]"
    )
    pad_thickness: Length = Field(gt=0.0, description="a pad's thickness along the stroke [m]")
    footprint: tuple[Length, Length] = Field(
        description="half extents of the hand's horizontal outline (TCP x, TCP y, fingers fully open) [m]: "
        "what a move over the table must clear"
    )
    bounds: tuple[Length, Length, Length] = Field(
        description="half extents of a box about the hand's root body that holds palm, fingers and pads [m]: "
        "the first, cheap test of what the hand may touch"
    )

    wrist: Wrist
    model: str | None = Field(
        None,
        description="the hand's own MJCF when it is separate from the arm (a hand file's `model`; the loader "
        "makes it absolute)",
    )

    @model_validator(mode="after")
    def _opening(self) -> Hand:
        if self.home_opening > self.max_opening:
            raise ValueError("home_opening exceeds max_opening")
        return self


class HandFile(FileModel, Hand):
    """A separate hand's ``hand.yaml``: its model beside it, and what an arm that carries it needs to know."""

    name: str = Field(pattern=_NAME, description="the hand's name, its folder's name")
    description: str = Field("", description="what the hand is, with the sources of its numbers")
    model: str | None = Field(description="the hand's MJCF, beside this file; its root body is `body`")

    noun: ClassVar[str] = "hand description"
    unlocated: ClassVar[type[SecrunError]] = RobotModelError


class Mount(Model):
    """Where an arm carries a separate hand."""

    hand: str = Field(description="the hand's description, a path from this file (`../hands/NAME/hand.yaml`)")
    body: str = Field(
        pattern=_NAME, description="the arm's flange body; the hand's root body goes at its frame"
    )
    excludes: tuple[str, ...] = Field(
        (), description="the arm's bodies the hand touches by construction (no contact between them)"
    )


class Workspace(Model):
    """Where objects may stand on the table, relative to the base [m]."""

    x: tuple[Length, Length] = Field(description="forward range from the base [m]")
    y: tuple[Length, Length] = Field(description="sideways range from the base [m]")
    max_height: Length = Field(
        gt=0.0, description="the highest point an object may reach above the table [m]"
    )

    def holds(self, x: float, y: float) -> bool:
        """True when the point (x, y) relative to the base [m] lies in the workspace's part of the table."""
        return self.x[0] <= x <= self.x[1] and self.y[0] <= y <= self.y[1]

    @model_validator(mode="after")
    def _ranges(self) -> Workspace:
        for axis, (lo, hi) in (("x", self.x), ("y", self.y)):
            if lo >= hi:
                raise ValueError(f"workspace {axis} range [{lo}, {hi}] is empty")
        return self


class RobotDescription(FileModel):
    """A robot's ``robot.yaml``: the model files, the arm, the hand, the wrist sensor and the workspace."""

    name: str = Field(pattern=_NAME, description="the robot's name, its folder's name")
    description: str = Field("", description="what the robot is, with the sources of its numbers")
    model: str = Field(description="the arm and hand MJCF, beside this file; never uses <include>")
    scene: str = Field(description="the robot on its table, with floor, light and camera, beside this file")
    camera: str = Field(pattern=_NAME, description="the scene's camera that decides what is hidden")
    arm: Arm
    hand: Hand | None = Field(None, description="the hand, when it is part of the arm's model")
    mount: Mount | None = Field(None, description="a separate hand the arm carries at its flange")
    workspace: Workspace

    @model_validator(mode="after")
    def _one_hand(self) -> RobotDescription:
        if (self.hand is None) == (self.mount is None):
            raise ValueError("a robot has either `hand` (in its model) or `mount` (a separate hand): one")
        return self

    noun: ClassVar[str] = "robot description"
    unlocated: ClassVar[type[SecrunError]] = RobotModelError

    @property
    def folder(self) -> Path:
        """The robot's folder (the description's own)."""
        return Path(self._source.path).parent if self._source is not None else ROBOTS / self.name

    @property
    def model_path(self) -> Path:
        """The arm and hand MJCF."""
        return self.folder / self.model

    @property
    def scene_path(self) -> Path:
        """The robot on its table."""
        return self.folder / self.scene

    @property
    def gripper(self) -> Hand:
        """The robot's hand (a separate one is loaded with the description)."""
        assert self.hand is not None, "a loaded description always holds its hand"
        return self.hand


#: The folder of separate hands, beside the robots.
HANDS = ROBOTS / "hands"


def robot_names() -> list[str]:
    """The robots secrun ships: each folder of ``robots/`` holding a description, sorted (the hands in
    ``robots/hands/`` are not robots by themselves)."""
    return sorted(p.parent.name for p in ROBOTS.glob(f"*/{DESCRIPTION_FILE}"))


def load_robot_file(path: str | Path) -> RobotDescription:
    """Loads and validates a robot description.

    Raises:
        SpecError: the problem, located in the file (``file:line:col: code: message``), a model file it
            names missing among them.
    """
    doc = load_file(path)
    robot = validate(doc, RobotDescription)
    robot._source = doc
    for key, file in (("model", robot.model_path), ("scene", robot.scene_path)):
        if not file.is_file():
            raise robot.error((key,), "missing-file", f"{file} does not exist")
    if robot.mount is not None:
        hand_path = robot.folder / robot.mount.hand
        if not hand_path.is_file():
            raise robot.error(("mount", "hand"), "missing-file", f"{hand_path} does not exist")
        robot = _with_hand(robot, load_hand_file(hand_path))
    return robot


def load_hand_file(path: str | Path) -> Hand:
    """Loads a separate hand's description; its ``model`` comes back as an absolute path.

    Raises:
        SpecError: the problem, located in the hand's file.
    """
    doc = load_file(path)
    hand = validate(doc, HandFile)
    hand._source = doc
    model = Path(path).parent / str(hand.model)
    if not model.is_file():
        raise hand.error(("model",), "missing-file", f"{model} does not exist")
    fields = {name: getattr(hand, name) for name in Hand.model_fields}
    return Hand(**{**fields, "model": str(model.resolve())})


def _with_hand(robot: RobotDescription, hand: Hand) -> RobotDescription:
    """The description with its separate hand in ``hand`` (the source document kept, for located errors)."""
    out = robot.model_copy(update={"hand": hand})
    out._source = robot._source
    return out


@cache
def load_robot(name: str = DEFAULT_ROBOT) -> RobotDescription:
    """The description of the shipped robot ``name`` (``robots/NAME/robot.yaml``), read once.

    Raises:
        RobotModelError: no robot of that name; the message lists those there are.
        SpecError: its description is invalid.
    """
    path = ROBOTS / name / DESCRIPTION_FILE
    if not path.is_file():
        known = ", ".join(robot_names()) or "none"
        raise RobotModelError(f"no robot named {name!r} (robots: {known})")
    return load_robot_file(path)


__all__ = (
    "DEFAULT_ROBOT",
    "DESCRIPTION_FILE",
    "HANDS",
    "HOME_KEY",
    "Arm",
    "Hand",
    "HandFile",
    "Mount",
    "Pad",
    "Reach",
    "RobotDescription",
    "SpecError",
    "Workspace",
    "Wrist",
    "load_hand_file",
    "load_robot",
    "load_robot_file",
    "robot_names",
)
