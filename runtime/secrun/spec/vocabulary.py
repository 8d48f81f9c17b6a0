"""The fixed vocabulary of seed 002: roles, relation pairs, relation values, types and sensors."""

from __future__ import annotations

from enum import Enum


class Role(str, Enum):
    """The four abstract objects of an action (seed 002 §II-A.1: subject, objects, adverb of place)."""

    TOOL = "tool"
    """The subject: the hand, or a tool the hand holds (knife, spoon)."""
    OBJ1 = "obj1"
    """The direct object: what the tool acts on."""
    OBJ2 = "obj2"
    """The indirect object, when the action has one (the bucket the cup is put on)."""
    PLACE = "place"
    """Where the action happens: the table, the floor."""


class RelationValue(str, Enum):
    """The value of a relation in one SEC column."""

    N = "N"
    """Not touching."""
    T = "T"
    """Touching."""
    A = "A"
    """Absent: one object is undefined or cannot be seen."""


class RelationType(str, Enum):
    """How a relation takes part in the action (seed 002 §II-A.2)."""

    VARIABLE = "variable"
    """Its changes are the events that make the action progress."""
    CONSTANT = "constant"
    """A precondition that must hold throughout; a change is a failure."""
    DONT_CARE = "dont_care"
    """Not watched."""


class Sensor(str, Enum):
    """Which sensor decides the relation."""

    TACTILE = "tactile"
    VISION = "vision"
    FORCE = "force"
    POSITION = "position"


class Contact(str, Enum):
    """What a relation's T means, when its sensor sees two objects."""

    TOUCHING = "touching"
    """The two touch (or are closer than the contact margin, with nothing between them)."""
    INSIDE = "inside"
    """The first is inside the second (a container or open box): touching it, its centre within the opening
    and down in it — not on the rim, not against the outer wall."""


class Capability(str, Enum):
    """What the object bound to a role must offer."""

    HAND = "hand"
    HELD_TOOL = "held_tool"
    GRASPABLE = "graspable"
    PUSHABLE = "pushable"
    SUPPORT = "support"
    CONTAINER = "container"
    CONTENT = "content"
    COVER = "cover"
    CUTTABLE = "cuttable"
    SURFACE = "surface"
    OBJECT = "object"
    """Any rigid object the scene holds; nothing more is asked of it (what a cover hides)."""
    UNUSED = "unused"


#: The six abstract relations in seed 002's fixed order R1..R6.
PAIRS: tuple[tuple[Role, Role], ...] = (
    (Role.TOOL, Role.OBJ1),
    (Role.TOOL, Role.OBJ2),
    (Role.TOOL, Role.PLACE),
    (Role.OBJ1, Role.OBJ2),
    (Role.OBJ1, Role.PLACE),
    (Role.OBJ2, Role.PLACE),
)

#: The pair names used as keys in action files, in row order: "tool-obj1", ...
PAIR_NAMES: tuple[str, ...] = tuple(f"{a.value}-{b.value}" for a, b in PAIRS)


def pair_label(row: int) -> str:
    """``R1 r(tool,obj1)`` for row index 0: how reports name a relation."""
    a, b = PAIRS[row]
    return f"R{row + 1} r({a.value},{b.value})"
