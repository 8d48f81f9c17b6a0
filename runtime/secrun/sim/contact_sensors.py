"""The MuJoCo contact sensors that tell sensing which objects touch: one per pair of objects and one per pad
× object, evaluated in C inside ``mj_step``, so that sensing reads touching flags from ``sensordata``
instead of scanning ``data.contact`` in Python. A single action's scene has them per pair of its roles
(:mod:`secrun.sim.scene`), a task's world per pair of its objects (:mod:`secrun.sim.task_scene`).
"""

from __future__ import annotations

from collections.abc import Callable, Hashable, Mapping
from typing import NamedTuple, TypeVar

import mujoco

from secrun.sim.bodies import TABLE_BODY
from secrun.spec.robot import Hand
from secrun.spec.scene import ObjectShape, ObjectSpec

#: Name of the contact sensor that counts contacts between an object (or a pad) and another.
CONTACT_SENSOR = "secrun_contact_{first}_{second}"
#: How the left and the right pad are written in a pair (the hand's pad geoms, each with a sensor against
#: every object but the hand).
PADS = ("pad_left", "pad_right")

K = TypeVar("K", bound=Hashable)
#: The MuJoCo object a sensor side names: (object type, name).
Side = tuple[mujoco.mjtObj, str]


class ContactPair(NamedTuple):
    """One sensed pair: ``first`` (an object's label or a pad's name), ``second`` (an object's key), the
    MuJoCo side of each, and the sensor's name."""

    first: str
    second: Hashable
    first_side: Side
    second_side: Side
    sensor: str


def contact_pairs(
    objects: Mapping[K, ObjectSpec], label: Callable[[K], str], hand: K | None, parts: Hand
) -> list[ContactPair]:
    """Every pair of the colliding ``objects`` (in their order), then every pad × object but the hand.

    Args:
        objects: the objects, keyed by role or by name; content never collides, so it has no sensor.
        label: how a key is written in a sensor's name and as a pair's ``first``.
        hand: the key of the robot's hand among ``objects``, or None (no pad sensors then).
        parts: the robot's hand: its root body and its pads' geoms.
    """
    kind = mujoco.mjtObj
    sides: dict[K, Side] = {}
    for key, spec in objects.items():
        if spec.shape is ObjectShape.HAND:
            sides[key] = (kind.mjOBJ_XBODY, parts.body)  # the hand's subtree: palm, fingers and pads
        elif spec.shape is ObjectShape.TABLE:
            sides[key] = (kind.mjOBJ_BODY, TABLE_BODY)
        elif spec.shape is not ObjectShape.CONTENT:
            sides[key] = (kind.mjOBJ_BODY, spec.name)
    keys = list(sides)
    out = [
        ContactPair(label(a), b, sides[a], sides[b], CONTACT_SENSOR.format(first=label(a), second=label(b)))
        for i, a in enumerate(keys)
        for b in keys[i + 1 :]
    ]
    if hand is not None and hand in sides:
        out += [
            ContactPair(
                pad, b, (kind.mjOBJ_GEOM, geom), sides[b], CONTACT_SENSOR.format(first=pad, second=label(b))
            )
            for pad, geom in zip(PADS, (parts.left.geom, parts.right.geom), strict=True)
            for b in keys
            if b != hand
        ]
    return out


def add_contact_sensors(spec: mujoco.MjSpec, pairs: list[ContactPair]) -> None:
    """One MuJoCo contact sensor (data "found") per pair."""
    for pair in pairs:
        sensor = spec.add_sensor(name=pair.sensor, type=mujoco.mjtSensor.mjSENS_CONTACT)
        sensor.objtype, sensor.objname = pair.first_side
        sensor.reftype, sensor.refname = pair.second_side
        sensor.intprm = [1, 0, 1]  # data = found, no reduction, one slot: the number of matching contacts


def contact_sensor_addresses(model: mujoco.MjModel, pairs: list[ContactPair]) -> dict[tuple[str, K], int]:
    """Each pair's ``sensordata`` index, keyed ``(first, second)``."""
    return {
        (pair.first, pair.second): int(model.sensor_adr[model.sensor(pair.sensor).id])  # type: ignore[misc]
        for pair in pairs
    }


__all__ = (
    "CONTACT_SENSOR",
    "PADS",
    "ContactPair",
    "add_contact_sensors",
    "contact_pairs",
    "contact_sensor_addresses",
)
