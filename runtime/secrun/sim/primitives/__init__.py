"""The simulated primitives: each primitive file's behaviour (secrun.primitives), on the MuJoCo world.

:func:`build` turns a spec primitive into its running behaviour; :func:`run_primitives` runs a list of
them on the controller's tick loop. The modules here are what the behaviours share: their context, the
Cartesian and joint references, targets, shapes, transit and arrival.
"""

from __future__ import annotations

from secrun.primitives.close import ClosePrimitive
from secrun.primitives.exert import ExertPrimitive
from secrun.primitives.grasp import GraspPrimitive
from secrun.primitives.move import MovePrimitive
from secrun.primitives.open import OpenPrimitive
from secrun.primitives.ungrasp import UngraspPrimitive
from secrun.sim.primitives.base import PrimitiveContext, SimPrimitive
from secrun.sim.primitives.positions import Target, held_object, held_tool, resolve
from secrun.sim.primitives.runner import run_primitives
from secrun.spec.primitives import MODELS, Primitive

#: The running class of each primitive kind (every registered primitive has one).
PRIMITIVES: dict[str, type[SimPrimitive]] = {kind: model.behaviour for kind, model in MODELS.items()}


def build(primitive: Primitive, ctx: PrimitiveContext) -> SimPrimitive:
    """The running behaviour of ``primitive`` (any registered primitive's model)."""
    return PRIMITIVES[primitive.kind](primitive, ctx)  # type: ignore[call-arg]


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
