"""The sensor kinds, one file each: how that kind decides a relation, registered.

Every module here but those named with a leading underscore (parts the kinds share: the registry and
:mod:`._content`) is one sensor kind, named as the sensor it registers: ``vision.py`` registers
``vision``, with ``@register(Sensor.VISION, sees=True)`` on its decider (:mod:`._kind`). The file holds
how that kind decides a row and its docstring says what T means and how the kind can be fooled.
:class:`secrun.sim.sensing.Sensing` looks each row's decider up here once, when it starts, and calls what
it returns every tick.

Adding a sensor kind is adding a file here, its member in :class:`secrun.spec.Sensor` (the name action
files write; the spec layer cannot import this package, so the name is its own), the schemas regenerated
(``python -m secrun.spec``), its tests and its line in the guide's §4 (actions/README.md). The check below
fails the import when a file and the names disagree.
"""

from __future__ import annotations

import importlib
import pkgutil

from secrun.sim.sensors._kind import ROLES, Decide, Decider, SensorKind, register, registered
from secrun.spec import Sensor

#: The sensor kind files of this package (module names, which are their sensors' names), sorted.
MODULES: tuple[str, ...] = tuple(
    sorted(info.name for info in pkgutil.iter_modules(__path__) if not info.name.startswith("_"))
)

for _name in MODULES:
    importlib.import_module(f"{__name__}.{_name}")


def _kinds() -> dict[Sensor, SensorKind]:
    """The registered kinds in the order of :class:`Sensor`, each file named as the sensor it registers
    and every sensor registered by one: anything else is a mistake caught here."""
    kinds = registered()
    names = sorted(sensor.value for sensor in kinds)
    if names != list(MODULES) or sorted(s.value for s in Sensor) != list(MODULES):
        raise RuntimeError(
            f"the sensor kind files {', '.join(MODULES)} must each register the sensor they are named after, "
            f"and every sensor of secrun.spec.Sensor ({', '.join(s.value for s in Sensor)}) be one; "
            f"registered: {', '.join(names)}"
        )
    for sensor, kind in kinds.items():
        if kind.module != f"{__name__}.{sensor.value}":
            raise RuntimeError(f"sensor {sensor.value!r} is registered by {kind.module}, not its own file")
    return {sensor: kinds[sensor] for sensor in Sensor}


#: Every sensor kind, by its sensor, in the order of :class:`secrun.spec.Sensor`.
KINDS: dict[Sensor, SensorKind] = _kinds()

__all__ = ("KINDS", "MODULES", "ROLES", "Decide", "Decider", "SensorKind", "register")
