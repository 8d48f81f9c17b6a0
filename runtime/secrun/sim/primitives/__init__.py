"""The simulated primitives of seed 002 (move, exert, open, close, grasp, ungrasp), one per file.

:func:`build` turns a spec primitive into a running :class:`SimPrimitive`; :func:`run_primitives` runs a list
of them on the controller's tick loop.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from secrun.sim.primitives.base import PrimitiveContext, SimPrimitive
from secrun.sim.primitives.exert import ExertPrimitive
from secrun.sim.primitives.gripper import ClosePrimitive, GraspPrimitive, OpenPrimitive, UngraspPrimitive
from secrun.sim.primitives.move import MovePrimitive
from secrun.sim.primitives.positions import Target, held_object, held_tool, resolve
from secrun.sim.primitives.runner import run_primitives
from secrun.spec import PRIMITIVE_NAMES, Primitive

#: The running class of each spec primitive kind.
PRIMITIVES: dict[str, Callable[[Any, PrimitiveContext], SimPrimitive]] = {
    "move": MovePrimitive,
    "exert": ExertPrimitive,
    "open": OpenPrimitive,
    "close": ClosePrimitive,
    "grasp": GraspPrimitive,
    "ungrasp": UngraspPrimitive,
}
assert tuple(PRIMITIVES) == PRIMITIVE_NAMES, "every spec primitive needs a simulated one"


def build(primitive: Primitive, ctx: PrimitiveContext) -> SimPrimitive:
    """The simulated primitive that runs ``primitive`` (a spec Move, Exert, Open, Close, Grasp or Ungrasp)."""
    return PRIMITIVES[primitive.kind](primitive, ctx)


__all__ = (
    "PRIMITIVES",
    "ClosePrimitive",
    "ExertPrimitive",
    "GraspPrimitive",
    "MovePrimitive",
    "OpenPrimitive",
    "PrimitiveContext",
    "SimPrimitive",
    "Target",
    "UngraspPrimitive",
    "build",
    "held_object",
    "held_tool",
    "resolve",
    "run_primitives",
)
