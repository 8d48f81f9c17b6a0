"""JSON Schemas (2020-12) generated from the models: what editors and plain jsonschema validate against."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

from pydantic import BaseModel

from secrun.spec.action import Action
from secrun.spec.robot import HandFile, RobotDescription
from secrun.spec.scene import Scene
from secrun.spec.task import Task

#: Each schema file and the model it is generated from.
SCHEMAS: dict[str, type[BaseModel]] = {
    "action.schema.json": Action,
    "hand.schema.json": HandFile,
    "robot.schema.json": RobotDescription,
    "scene.schema.json": Scene,
    "task.schema.json": Task,
}


def register(filename: str, model: type[BaseModel]) -> None:
    """Add a model whose schema ``python -m secrun.spec`` writes (for a file kind beyond those in SCHEMAS)."""
    if filename in SCHEMAS and SCHEMAS[filename] is not model:
        raise ValueError(f"schema {filename} is already generated from {SCHEMAS[filename].__name__}")
    SCHEMAS[filename] = model


def schema_of(model: type[BaseModel], filename: str) -> dict[str, Any]:
    """The JSON Schema of ``model``, with the 2020-12 dialect and an id named after ``filename``."""
    body = model.model_json_schema(by_alias=True, mode="validation")
    return {
        "$schema": "https://json-schema.org/draft/2020-12/schema",
        "$id": f"https://secrun.dev/schemas/{filename}",
        **body,
    }


def render(model: type[BaseModel], filename: str) -> str:
    """The schema as the committed file holds it."""
    return json.dumps(schema_of(model, filename), indent=2, sort_keys=False) + "\n"


def write_all(folder: Path) -> list[Path]:
    """Write every registered schema into ``folder``; returns the paths written."""
    folder.mkdir(parents=True, exist_ok=True)
    written = []
    for filename, model in SCHEMAS.items():
        target = folder / filename
        target.write_text(render(model, filename))
        written.append(target)
    return written


def stale(folder: Path) -> list[str]:
    """The schema files in ``folder`` that differ from what the models generate now."""
    return [
        name
        for name, model in SCHEMAS.items()
        if not (folder / name).is_file() or (folder / name).read_text() != render(model, name)
    ]
