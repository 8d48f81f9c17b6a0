"""``knock``: a push on an object, as a hand or an elbow would give it (obj2 knocked off the table).

The push is an external force at the object's centre of mass for ``push`` seconds, sized to change its
velocity by ``speed`` along ``direction`` (its weight is compensated while an upward push lasts), and then
it is gone: what follows is the object's own flight and fall. What the object carries (a cube in an open
box, a cup on a bucket, the soup in a bowl: :mod:`~secrun.sim.faults.stacks`) is pushed by it through
their contacts, as in a real knock, and counts in the force: the push changes the velocity of the object
with its load by ``speed``. A liquid is knocked with its container. The table and fixed objects cannot be
knocked.

Its cases (:mod:`.suite`): in every constant cell whose pair it can separate, the object knocked off what
it rests on (T), or into the other object (N), halfway through the state → ``constant_violation`` there.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Literal

import numpy as np

from secrun.exceptions import FaultError
from secrun.fsm import FailureKind
from secrun.sim.faults import stacks
from secrun.sim.faults.cells import Cell, constant_target
from secrun.sim.faults.generators import CellKind, generates
from secrun.sim.faults.physical import PhysicalFault
from secrun.sim.faults.syntax import register
from secrun.spec import RelationValue, Role, pair_label

#: Unit vectors of the directions a knock can take ("away" is computed from the tool at onset).
DIRECTIONS = {
    "up": (0.0, 0.0, 1.0),
    "down": (0.0, 0.0, -1.0),
    "+x": (1.0, 0.0, 0.0),
    "-x": (-1.0, 0.0, 0.0),
    "+y": (0.0, 1.0, 0.0),
    "-y": (0.0, -1.0, 0.0),
}


@register
@dataclass(kw_only=True)
class Knock(PhysicalFault):
    """An impulse on an object."""

    name = "knock"
    summary = "a push on an object: its velocity changes by `speed` along `direction` within `push` seconds"

    role: Role = field(default=Role.OBJ2, metadata={"doc": "the object knocked"})
    speed: float = field(default=1.0, metadata={"doc": "the velocity change the push gives it [m/s]"})
    direction: Literal["up", "down", "+x", "-x", "+y", "-y", "away", "toward"] = field(
        default="up",
        metadata={"doc": "which way; away = up and away from the tool at 45 deg; toward = at `toward`"},
    )
    toward: Role | None = field(
        default=None, metadata={"doc": "direction toward: the object to knock it into (sliding there)"}
    )
    push: float = field(default=0.02, metadata={"doc": "how long the push lasts [s]"})

    def check(self) -> None:
        if self.speed <= 0 or self.push <= 0:
            raise FaultError(f"fault {self.label!r}: speed and push must be positive")
        if (self.direction == "toward") != (self.toward is not None):
            raise FaultError(f"fault {self.label!r}: give toward=ROLE exactly with direction=toward")
        if self.toward is self.role:
            raise FaultError(f"fault {self.label!r}: toward names the object knocked; give another role")

    def bind_targets(self) -> None:
        obj = self.object(self.role)
        if obj.kind == "content" or self.static(obj):
            obj = self.movable(self.role, "knocked")  # a liquid's container; a fixed object is refused
        self._obj = obj
        self._toward = self.object(self.toward) if self.toward is not None else None

    def apply(self) -> str:
        obj, data = self._obj, self.data
        speed = self.speed
        if self._toward is not None:
            # Slide it into the other object: fast enough that sliding friction cannot stop it short.
            line = self._toward.position(data) - obj.position(data)
            line[2] = 0.0
            gap = max(0.0, float(np.linalg.norm(line)) - float(obj.half_size[0] + self._toward.half_size[0]))
            mu = float(self.model.geom_friction[obj.geoms[0], 0]) if obj.geoms else 1.0
            speed = max(speed, 1.5 * float(np.sqrt(2.0 * mu * 9.81 * (gap + 0.02))))
            unit = line / max(float(np.linalg.norm(line)), 1e-9)
        elif self.direction == "away":
            away = obj.position(data) - self.world.sensing.working_point(data)
            away[2] = 0.0
            norm = float(np.linalg.norm(away))
            horizontal = away / norm if norm > 1e-6 else np.array([1.0, 0.0, 0.0])
            unit = (horizontal + np.array([0.0, 0.0, 1.0])) / np.sqrt(2.0)
        else:
            unit = np.array(DIRECTIONS[self.direction])
        load = stacks.carried(self.world, obj)
        mass = sum(float(self.model.body_subtreemass[o.body]) for o in (obj, *load))
        force = mass * speed / self.push * unit
        if unit[2] > 0:
            force[2] -= mass * self.model.opt.gravity[2]  # lift its weight too, while the push lasts
        data.xfrc_applied[obj.body, :3] = force
        carrying = f", carrying the {stacks.names(self.world, load)}" if load else ""
        return (
            f"{stacks.names(self.world, [obj])} ({obj.role.value}){carrying}, "
            f"{float(np.linalg.norm(force)):.1f} N for {self.push:g} s"
        )

    @property
    def spent(self) -> bool:
        return self.onset is not None and self.now - self.onset >= self.push - 1e-9

    def clear(self) -> None:
        self.data.xfrc_applied[self._obj.body, :3] = 0.0


@generates(Knock, CellKind.CONSTANT, order=10)
def knock_case(cell: Cell) -> None:
    """The object of a constant cell's pair knocked off the other, or into it."""
    pair = constant_target(cell, "knock")
    if pair is None:
        return
    chain, row, name = cell.chain, cell.row, cell.name
    assert row is not None
    target, other, value = pair.target, pair.other, pair.value
    contents = [r for r in (pair.a, pair.b) if chain.profile.kinds.get(r) == "content"]
    pressed = [r for r in pair.objects if chain.pressed(cell.state, r)]
    expected = cell.expects(FailureKind.CONSTANT_VIOLATION)
    if contents:
        cell.skip(
            "knock", f"the {contents[0]} moves with its container: no knock separates them (remove covers it)"
        )
    elif pressed:
        cell.skip(
            "knock", f"in {name} the tool presses the {pressed[0]} down: no knock lifts it (remove covers it)"
        )
    elif value is RelationValue.T:
        cell.case(
            "knock",
            f"knock@{name}:role={target},direction=up,after={pair.after}",
            expected,
            f"the {target} knocked up off the {other}",
        )
    elif value is RelationValue.N and other not in ("tool", "place"):
        cell.case(
            "knock",
            f"knock@{name}:role={target},direction=toward,toward={other},after={pair.after}",
            expected,
            f"the {target} knocked into the {other}",
        )
    else:
        cell.skip("knock", f"{pair_label(row)} is constant {value.value}: no knock makes it change reliably")


__all__ = ("DIRECTIONS", "Knock", "knock_case")
