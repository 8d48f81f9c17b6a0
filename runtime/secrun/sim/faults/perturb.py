"""Perturbations a chain must tolerate: ``noise`` on the poses primitives see, ``mass`` and ``friction``.

Unlike the faults, these are not meant to break anything: a real scene is never exactly the one written,
and the runtime's diagnosis is only worth trusting if ordinary deviations raise no alarm. They act at their
onset (by default the start of the run) and are undone at its end. A mass on a fixed object (the table)
or a friction on one that touches nothing (a liquid) would change nothing: refused before the run.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import mujoco
import numpy as np

from secrun.exceptions import FaultError
from secrun.sim.faults.generators import no_cases
from secrun.sim.faults.physical import PhysicalFault
from secrun.sim.faults.syntax import register
from secrun.spec import Role


@register
@dataclass(kw_only=True)
class Noise(PhysicalFault):
    """Pose-estimate noise."""

    name = "noise"
    summary = "Gaussian noise on every object position a primitive resolves a target from (vision error)"

    sigma: float = field(default=0.001, metadata={"doc": "standard deviation per axis [m]"})

    def check(self) -> None:
        if not 0.0 <= self.sigma <= 0.05:
            raise FaultError(f"fault {self.label!r}: sigma {self.sigma:g} must lie in 0..0.05 m")

    def apply(self) -> str:
        self._saved = (self.world.ctx.pose_noise, self.world.ctx.rng)
        self.world.ctx.pose_noise = self.sigma
        self.world.ctx.rng = self.rng
        return f"object positions seen by the primitives, {self.sigma * 1e3:g} mm per axis"

    def clear(self) -> None:
        self.world.ctx.pose_noise, self.world.ctx.rng = self._saved


@dataclass(kw_only=True)
class _Scale(PhysicalFault):
    role: Role = field(default=Role.OBJ1, metadata={"doc": "the object"})
    scale: float = field(default=1.2, metadata={"doc": "factor on the written value"})

    def check(self) -> None:
        if not 0.1 <= self.scale <= 10.0:
            raise FaultError(f"fault {self.label!r}: scale {self.scale:g} must lie in 0.1..10")

    def bind_targets(self) -> None:
        self._obj = self.object(self.role)


def _derive(model: mujoco.MjModel) -> None:
    """Recomputes what MuJoCo derives from masses (subtree masses, ...). mj_setConst poses the model at
    qpos0 in the data it is given, so it gets a scratch one, never the running simulation's."""
    mujoco.mj_setConst(model, mujoco.MjData(model))


@register
@dataclass(kw_only=True)
class Mass(_Scale):
    """A heavier or lighter object."""

    name = "mass"
    summary = "an object's mass (and inertia) scaled"

    def bind_targets(self) -> None:
        super().bind_targets()
        if self.static(self._obj):
            what = f"the {self._obj.name} ({self.role.value})"
            raise self.refuse(f"{what} is fixed in the scene: its mass changes nothing")

    def apply(self) -> str:
        model, body = self.model, self._obj.body
        bodies = [b for b in range(model.nbody) if b == body or model.body_parentid[b] == body]
        self._saved = [(b, float(model.body_mass[b]), model.body_inertia[b].copy()) for b in bodies]
        for b in bodies:
            model.body_mass[b] *= self.scale
            model.body_inertia[b] *= self.scale
        _derive(model)
        return f"{self._obj.name} ({self.role.value}) mass x{self.scale:g}"

    def clear(self) -> None:
        for b, mass, inertia in self._saved:
            self.model.body_mass[b], self.model.body_inertia[b] = mass, inertia
        _derive(self.model)


@register
@dataclass(kw_only=True)
class Friction(_Scale):
    """A more or less slippery object."""

    name = "friction"
    summary = "an object's sliding friction scaled"

    def bind_targets(self) -> None:
        super().bind_targets()
        if not self._obj.geoms:
            what = f"the {self._obj.name} ({self.role.value})"
            raise self.refuse(f"{what} touches nothing: its friction changes nothing")

    def apply(self) -> str:
        geoms = np.array(self._obj.geoms, dtype=int)
        self._saved_friction = self.model.geom_friction[geoms, 0].copy()
        self.model.geom_friction[geoms, 0] *= self.scale
        return f"{self._obj.name} ({self.role.value}) friction x{self.scale:g}"

    def clear(self) -> None:
        self.model.geom_friction[np.array(self._obj.geoms, dtype=int), 0] = self._saved_friction


# A perturbation is to be tolerated, not detected: the generated suite, whose cases each predict a
# diagnosis, has none of it.
no_cases(Noise, Mass, Friction, why="a perturbation the chain must tolerate: no diagnosis to predict")


__all__ = ("Friction", "Mass", "Noise")
