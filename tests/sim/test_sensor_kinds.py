"""A sensor kind is one file: secrun/sim/sensors/KIND.py holds how that kind decides a relation, registered
(docs/design.md §2); sensing looks each row's decider up once and names no kind itself."""

from __future__ import annotations

import re
from pathlib import Path
from typing import Any

import pytest

import secrun.sim.sensing
import secrun.sim.sensors
from secrun.paths import ACTIONS
from secrun.sim.sensing import Sensing
from secrun.sim.sensors import KINDS, MODULES, register
from secrun.sim.sensors._kind import registered
from secrun.spec import RelationValue, Sensor
from tests.support.scenes import code_scene

N, T, A = RelationValue.N, RelationValue.T, RelationValue.A
R1, R5 = 0, 4
PACKAGE = Path(secrun.sim.sensors.__file__).parent
FILES = sorted(p.stem for p in PACKAGE.glob("*.py") if not p.name.startswith("_"))


def test_the_registry_is_exactly_the_files_of_the_sensor_package() -> None:
    assert FILES == list(MODULES) == sorted(sensor.value for sensor in KINDS)
    assert list(KINDS) == list(Sensor), "in the order of the spec's sensors"


@pytest.mark.parametrize("sensor", list(Sensor), ids=lambda s: s.value)
def test_each_spec_sensor_has_exactly_one_registered_kind(sensor: Sensor) -> None:
    assert [kind for kind in registered().values() if kind.sensor is sensor] == [KINDS[sensor]]
    assert FILES.count(sensor.value) == 1


@pytest.mark.parametrize("sensor", list(KINDS), ids=lambda s: s.value)
def test_each_kind_is_its_file_with_its_decider(sensor: Sensor) -> None:
    kind = KINDS[sensor]
    assert kind.sensor is sensor and callable(kind.decider)
    assert kind.module == kind.decider.__module__ == f"secrun.sim.sensors.{sensor.value}"
    module = getattr(secrun.sim.sensors, sensor.value)
    assert module.__doc__ and module.__doc__.startswith(f"``{sensor.value}``: "), (
        "the file says what the kind's T means"
    )


@pytest.mark.parametrize("sensor", list(KINDS), ids=lambda s: s.value)
def test_each_kind_has_its_row_in_the_guide(sensor: Sensor) -> None:
    guide = (ACTIONS / "README.md").read_text()
    section = guide.split("## 4. The six relations and their sensors", 1)[1].split("\n## ", 1)[0]
    assert f"\n| `{sensor.value}` |" in section, f"actions/README.md §4 has no row for `{sensor.value}`"


def test_only_vision_sees() -> None:
    assert [sensor for sensor, kind in KINDS.items() if kind.sees] == [Sensor.VISION]


def test_a_sensor_is_registered_once() -> None:
    with pytest.raises(ValueError, match="'vision' is already registered by secrun.sim.sensors.vision"):
        register(Sensor.VISION)(KINDS[Sensor.VISION].decider)
    assert registered()[Sensor.VISION] is KINDS[Sensor.VISION]


def test_sensing_names_no_kind() -> None:
    """The tick calls the rows' deciders: sensing.py names a sensor only as the default without an action."""
    source = Path(secrun.sim.sensing.__file__).read_text()
    assert re.findall(r"Sensor\.(\w+)", source) == ["VISION"]


@pytest.fixture(scope="module")
def cube_on_the_table() -> Any:  # noqa: ANN401
    cube = {"name": "cube", "shape": "box", "size": [0.04] * 3, "pose": {"pos": [0.5, 0.0]}, "mass": 0.1}
    return code_scene({"obj1": cube | {"capabilities": ["graspable"]}})


@pytest.mark.parametrize("sensor", list(KINDS), ids=lambda s: s.value)
def test_each_kind_decides_a_row_and_a_pair_without_the_tool_as_vision(
    sensor: Sensor, cube_on_the_table: Any
) -> None:
    sensing = Sensing(cube_on_the_table, sensors=(sensor,) * 6)
    values = sensing.sense()
    assert values[R1] is N, f"{sensor.value}: the hand at home does not touch the cube"
    assert values[R5] is T, (
        f"{sensor.value} on r(obj1,place) is decided as by vision: the cube is on the table"
    )
    assert [row for row, _ in sensing._deciders] == [R1, 2, R5], "one decider per row whose roles are bound"
