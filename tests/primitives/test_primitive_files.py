"""A primitive is one file: secrun/primitives/KIND.py holds its model and its behaviour, and adding one such
file is all it takes for the schema, validation and the simulated world to know it (docs/design.md §2)."""

from __future__ import annotations

import json
import shutil
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest

import secrun
import secrun.primitives
from secrun.paths import ACTIONS, ROOT, SCHEMAS
from secrun.sim.primitives import PRIMITIVES
from secrun.spec.primitive import Behaviour, PrimitiveModel
from secrun.spec.primitives import MODELS, PRIMITIVE_NAMES

PACKAGE = Path(secrun.primitives.__file__).parent
FILES = sorted(p.stem for p in PACKAGE.glob("*.py") if not p.name.startswith("_"))


def test_the_registry_is_exactly_the_files_of_the_primitive_package() -> None:
    assert list(PRIMITIVE_NAMES) == FILES == list(secrun.primitives.MODULES)
    assert set(PRIMITIVES) == set(MODELS) == set(FILES)


@pytest.mark.parametrize("kind", PRIMITIVE_NAMES)
def test_each_file_holds_its_model_and_its_behaviour(kind: str) -> None:
    model = MODELS[kind]
    assert issubclass(model, PrimitiveModel) and model.kind == kind
    assert issubclass(model.behaviour, Behaviour) and PRIMITIVES[kind] is model.behaviour
    assert model.__module__ == model.behaviour.__module__ == f"secrun.primitives.{kind}"
    assert model.__doc__ and all(f.description for f in model.model_fields.values() if f.is_required()), (
        "the model says what it is and what each required field means (the schema shows it)"
    )


@pytest.mark.parametrize("kind", PRIMITIVE_NAMES)
def test_each_kind_is_in_the_action_schema(kind: str) -> None:
    schema = json.loads((SCHEMAS / "action.schema.json").read_text())
    item = schema["$defs"][f"{MODELS[kind].__name__}Item"]
    assert list(item["properties"]) == [kind]


@pytest.mark.parametrize("kind", PRIMITIVE_NAMES)
def test_each_kind_has_its_row_in_the_guide(kind: str) -> None:
    guide = (ACTIONS / "README.md").read_text()
    section = guide.split("## 7. Primitives", 1)[1].split("\n## ", 1)[0]
    assert f"\n| `{kind}` |" in section, f"actions/README.md §7 has no row for `{kind}`"


#: A primitive nobody ships: waves the hand's fingers `times` times. Its file is all that is added.
WAVE = '''
"""``wave``: open and close the hand ``times`` times (a test's primitive)."""

from __future__ import annotations

from typing import ClassVar

from pydantic import Field

from secrun.spec.primitive import Behaviour, PrimitiveModel, register


class Wave(PrimitiveModel):
    """Open and close the hand."""

    kind: ClassVar[str] = "wave"
    times: int = Field(2, ge=1, le=5, description="how often")


@register(Wave)
class WavePrimitive(Behaviour):
    def __init__(self, spec: Wave, ctx: object) -> None:
        super().__init__(ctx)  # type: ignore[arg-type]
        self.label, self._left = spec.label, spec.times

    def step(self) -> None:
        self._left -= 1

    @property
    def done(self) -> bool:
        return self._left <= 0
'''

PROBE = """
import sys
from secrun.spec import load_action
from secrun.spec.schema import render, SCHEMAS
from secrun.exceptions import SpecError
action = load_action(sys.argv[1])
print(" ".join(p.kind for p in action.outputs(2)))
print("wave" in render(SCHEMAS["action.schema.json"], "action.schema.json"))
print(any(m.startswith(("mujoco", "secrun.sim")) for m in sys.modules))
try:
    load_action(sys.argv[2])
except SpecError as err:
    print(err.code, "wave" in str(err))
from secrun.sim.primitives import PRIMITIVES
print(PRIMITIVES["wave"].__name__)
"""


def test_a_new_primitive_is_one_file(tmp_path: Path) -> None:
    """A copy of the package plus wave.py: actions may write it (as a bare name too, its fields having
    defaults), the schema and the unknown-primitive message name it, and the world builds its behaviour,
    while loading an action still loads no physics."""
    runtime = tmp_path / "runtime"
    shutil.copytree(
        Path(secrun.__file__).parent, runtime / "secrun", ignore=shutil.ignore_patterns("__pycache__")
    )
    (runtime / "secrun" / "primitives" / "wave.py").write_text(textwrap.dedent(WAVE))
    text = (ACTIONS / "put_on.yaml").read_text()
    waving = tmp_path / "waving" / "put_on.yaml"
    waving.parent.mkdir()
    waving.write_text(
        text.replace("  S2: [{move: lifted}]", "  S2: [{move: lifted}, wave, {wave: {times: 3}}]")
    )
    bad = tmp_path / "bad" / "put_on.yaml"
    bad.parent.mkdir()
    bad.write_text(text.replace("  S2: [{move: lifted}]", "  S2: [{move: lifted}, {wav: {}}]"))
    result = subprocess.run(
        [sys.executable, "-c", PROBE, str(waving), str(bad)],
        capture_output=True,
        text=True,
        timeout=120,
        check=False,
        env={"PYTHONPATH": str(runtime), "SECRUN_ROOT": str(ROOT), "PATH": "/usr/bin:/bin"},
    )
    assert result.returncode == 0, result.stderr
    assert result.stdout.splitlines() == [
        "move wave wave",
        "True",
        "False",
        "unknown-primitive True",
        "WavePrimitive",
    ]
