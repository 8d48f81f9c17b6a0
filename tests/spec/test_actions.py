"""Every action in actions/ lints clean, validates with plain jsonschema, and opens as the guide says."""

from __future__ import annotations

import json
import re
from pathlib import Path

import jsonschema
import pytest
import yaml

from secrun.paths import ACTIONS, SCHEMAS
from secrun.spec import Action, lint_document, lint_file, load_action, load_text

FILES = sorted(ACTIONS.glob("*.yaml"))
SCHEMA_LINE = "# yaml-language-server: $schema=../schemas/action.schema.json"
#: The actions the library promises (seed 002 Table II, seeds 000 and 001).
REQUIRED = {"push", "poke", "put_on", "take_down", "pick_place", "stir", "hide", "uncover", "cut", "chop"}


@pytest.fixture(scope="module")
def validator() -> jsonschema.Draft202012Validator:
    schema = json.loads((SCHEMAS / "action.schema.json").read_text())
    jsonschema.Draft202012Validator.check_schema(schema)
    return jsonschema.Draft202012Validator(schema)


def test_the_library_is_complete() -> None:
    assert {p.stem for p in FILES} >= REQUIRED


@pytest.mark.parametrize("path", FILES, ids=[p.stem for p in FILES])
def test_action_lints_clean(path: Path) -> None:
    findings = lint_file(path)
    assert findings == [], "\n".join(map(str, findings))
    assert isinstance(load_action(path), Action)


@pytest.mark.parametrize("path", FILES, ids=[p.stem for p in FILES])
def test_action_validates_with_plain_jsonschema(
    path: Path, validator: jsonschema.Draft202012Validator
) -> None:
    data = yaml.safe_load(path.read_text())
    errors = [f"{'/'.join(map(str, e.absolute_path))}: {e.message}" for e in validator.iter_errors(data)]
    assert errors == []


@pytest.mark.parametrize("path", FILES, ids=[p.stem for p in FILES])
def test_action_opens_with_the_schema_line_and_a_plain_comment(path: Path) -> None:
    lines = path.read_text().splitlines()
    assert lines[0] == SCHEMA_LINE
    assert re.match(r"# \w", lines[1]), "the second line says what the action does, in plain words"


@pytest.mark.parametrize("path", FILES, ids=[p.stem for p in FILES])
def test_action_is_documented_in_the_guide(path: Path) -> None:
    guide = (ACTIONS / "README.md").read_text()
    assert f"[{path.stem}]({path.name})" in guide, f"add {path.stem} to the table in actions/README.md"


def test_the_guides_worked_example_lints_clean(tmp_path: Path) -> None:
    guide = (ACTIONS / "README.md").read_text()
    blocks = re.findall(r"```yaml\n(.*?)```", guide, flags=re.DOTALL)
    example = next(b for b in blocks if b.startswith(SCHEMA_LINE))
    name = re.search(r"^name: (\w+)$", example, flags=re.MULTILINE)
    assert name is not None
    findings = lint_document(load_text(example, tmp_path / f"{name[1]}.yaml"))
    assert findings == [], "\n".join(map(str, findings))
