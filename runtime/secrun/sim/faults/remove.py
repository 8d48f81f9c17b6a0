"""``remove``: an object taken out of the scene, so nothing can see or touch it (its relations read A).

The object is moved far out of the camera's view, its contacts are switched off and it is pinned there; a
liquid (content) is lifted out of its container. When the fault ends (``lasts``), the object is put back
where it was, its contacts on again.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import mujoco
import numpy as np

from secrun.sim.faults.physical import PhysicalFault
from secrun.sim.faults.syntax import register
from secrun.spec import Role

#: How far a removed liquid is lifted out of its container [m] (out of any camera's view).
CONTENT_LIFT = 50.0


@register
@dataclass(kw_only=True)
class Remove(PhysicalFault):
    """An object out of the scene."""

    name = "remove"
    summary = "an object taken out of the scene: out of view, untouchable (its vision relations read A)"

    role: Role = field(default=Role.OBJ1, metadata={"doc": "the object removed"})

    def bind_targets(self) -> None:
        self._obj = self.object(self.role)
        self._saved: dict[str, np.ndarray] = {}

    def apply(self) -> str:
        obj, model, data = self._obj, self.model, self.data
        if self.free_joint(obj) is None:
            # A liquid is a body inside its container: lift it out by its offset in the container.
            self._saved["body_pos"] = model.body_pos[obj.body].copy()
            model.body_pos[obj.body, 2] += CONTENT_LIFT
            mujoco.mj_forward(model, data)
            return f"{obj.name} ({self.role.value}), lifted out of its container"
        geoms = np.array(obj.geoms, dtype=int)
        self._saved["contype"] = model.geom_contype[geoms].copy()
        self._saved["conaffinity"] = model.geom_conaffinity[geoms].copy()
        self._saved["pose"] = data.qpos[self.free_joint(obj)[0] :][:7].copy()
        model.geom_contype[geoms] = 0
        model.geom_conaffinity[geoms] = 0
        self.move_by([obj], self.fixtures.removed_spot() - obj.position(data))
        if self.fixtures.can_pin(obj):
            self.fixtures.pin(obj)
        return f"{obj.name} ({self.role.value}), taken out of the scene"

    def restore(self) -> None:
        """At the end of the run the object stays out of the scene; only its contacts are switched back on
        (it is pinned far away, where it touches nothing)."""
        if "contype" in self._saved:
            geoms = np.array(self._obj.geoms, dtype=int)
            self.model.geom_contype[geoms] = self._saved["contype"]
            self.model.geom_conaffinity[geoms] = self._saved["conaffinity"]

    def clear(self) -> None:
        obj, model, data = self._obj, self.model, self.data
        if "body_pos" in self._saved:
            model.body_pos[obj.body] = self._saved["body_pos"]
        else:
            if self.fixtures.can_pin(obj):
                self.fixtures.unpin(obj)
            qpos, dof = self.free_joint(obj)
            data.qpos[qpos : qpos + 7] = self._saved["pose"]
            data.qvel[dof : dof + 6] = 0.0
            geoms = np.array(obj.geoms, dtype=int)
            model.geom_contype[geoms] = self._saved["contype"]
            model.geom_conaffinity[geoms] = self._saved["conaffinity"]
        mujoco.mj_forward(model, data)


__all__ = ("CONTENT_LIFT", "Remove")
