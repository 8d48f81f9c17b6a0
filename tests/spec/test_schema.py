"""The committed JSON Schemas are what the models generate now, and valid 2020-12 schemas."""

from __future__ import annotations

import json

import jsonschema
import pytest

from secrun.paths import SCHEMAS
from secrun.spec import schema
from secrun.spec.__main__ import main

NAMES = sorted(schema.SCHEMAS)


@pytest.mark.parametrize("name", NAMES)
def test_committed_schema_is_not_stale(name: str) -> None:
    committed = SCHEMAS / name
    assert committed.is_file(), f"{committed} is missing; run `python -m secrun.spec`"
    assert committed.read_text() == schema.render(schema.SCHEMAS[name], name), (
        f"{committed} is stale; run `python -m secrun.spec`"
    )


@pytest.mark.parametrize("name", NAMES)
def test_committed_schema_is_a_valid_2020_12_schema(name: str) -> None:
    body = json.loads((SCHEMAS / name).read_text())
    assert body["$schema"] == "https://json-schema.org/draft/2020-12/schema"
    jsonschema.Draft202012Validator.check_schema(body)


def test_check_flag_agrees(tmp_path) -> None:
    assert main(["--check"]) == 0
    assert main(["--check", "--out", str(tmp_path)]) == 1, "an empty folder holds only stale schemas"
    assert main(["--out", str(tmp_path)]) == 0
    assert main(["--check", "--out", str(tmp_path)]) == 0
