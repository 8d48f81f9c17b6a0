"""The registry of sensor kinds: how each kind decides a relation, registered by its file.

A sensor kind registers a *decider*, ``decider(sensing, row, a, b)``: called once per decided row when
:class:`secrun.sim.sensing.Sensing` starts (row ``row``, roles ``a`` and ``b``, both present and neither
content), it returns the row's per-tick test, ``decide(data, read) -> bool``: touching now, from the
MuJoCo ``data`` and this tick's gather of ``sensordata`` (``read``: the scene's contact sensors, then the
two touch sensors, as Python floats). Whatever the decider can fix for the whole run (sensor addresses,
thresholds, objects) it binds into ``decide``, so the tick pays one call per row and no dispatch.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import TYPE_CHECKING

import mujoco

from secrun.spec import Role, Sensor

if TYPE_CHECKING:
    from secrun.sim.sensing import Sensing

#: The four roles in the order of the role indices the deciders are given (tool 0, ..., place 3).
ROLES: tuple[Role, ...] = (Role.TOOL, Role.OBJ1, Role.OBJ2, Role.PLACE)
#: One row's per-tick test: touching now, from the data and this tick's sensor ``read``.
Decide = Callable[[mujoco.MjData, list[float]], bool]
#: A sensor kind's decider: ``(sensing, row, a, b)`` -> the row's per-tick test, made once at the start.
Decider = Callable[["Sensing", int, int, int], Decide]


@dataclass(frozen=True)
class SensorKind:
    """A registered sensor kind.

    Attributes:
        sensor: the name action files write (``[variable, tactile]``).
        decider: how it decides a row (the module docstring).
        sees: it reads an object absent (A) when the scene camera cannot see it: only a camera does; touch,
            force and proprioception never read A.
        module: the file that registered it.
    """

    sensor: Sensor
    decider: Decider
    sees: bool
    module: str


_REGISTRY: dict[Sensor, SensorKind] = {}


def register(sensor: Sensor, *, sees: bool = False) -> Callable[[Decider], Decider]:
    """Decorates a sensor kind's file's decider: registers it as how ``sensor`` decides a row."""

    def bind(decider: Decider) -> Decider:
        known = _REGISTRY.get(sensor)
        if known is not None:
            raise ValueError(f"sensor {sensor.value!r} is already registered by {known.module}")
        _REGISTRY[sensor] = SensorKind(sensor, decider, sees, decider.__module__)
        return decider

    return bind


def registered() -> dict[Sensor, SensorKind]:
    """Every registered sensor kind, in the order their files were imported."""
    return dict(_REGISTRY)


def never(data: mujoco.MjData, read: list[float]) -> bool:
    """A row that never reads touching (its pair has no contact sensor)."""
    return False


def in_contact(sensing: Sensing, row: int) -> Decide:
    """Row ``row``'s contact sensor reads contact (a pair with no sensor never does)."""
    k = sensing.row_sensor[row]
    if k is None:
        return never

    def decide(data: mujoco.MjData, read: list[float]) -> bool:
        return read[k] > 0

    return decide


__all__ = ("ROLES", "Decide", "Decider", "SensorKind", "in_contact", "never", "register", "registered")
