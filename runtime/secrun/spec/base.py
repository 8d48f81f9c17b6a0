"""The base of every file model: unknown keys are errors, numbers are numbers, models are immutable once
loaded."""

from __future__ import annotations

from typing import Any

from pydantic import BaseModel, ConfigDict, GetCoreSchemaHandler
from pydantic_core import CoreSchema

#: The core-schema types whose values are taken only as they are written (see :class:`Model`).
_STRICT_TYPES = ("float", "int", "bool")


def _make_strict(node: Any) -> None:
    """Mark every number, whole-number and boolean schema inside a core schema as strict (in place)."""
    if isinstance(node, dict):
        if node.get("type") in _STRICT_TYPES:
            node["strict"] = True
        for value in node.values():
            _make_strict(value)
    elif isinstance(node, list | tuple):
        for value in node:
            _make_strict(value)


class Model(BaseModel):
    """A model read from a user's file: a misspelt key is an error, not silently ignored.

    Numbers, whole numbers and booleans are strict, as the JSON Schemas say: a number field takes numbers
    only, so ``height: yes`` (a YAML 1.1 boolean) and ``height: "0.1"`` (a string) are refused instead of
    read as 1.0 m and 0.1 m; a whole-number field refuses 2.5 and ``true``, a boolean field 1 and ``"yes"``.
    Everything else converts as usual: a list fills a tuple, a string an enum.
    """

    # NaN and infinity describe no physical quantity, and NaN slips through range checks: refuse both.
    model_config = ConfigDict(
        extra="forbid", frozen=True, populate_by_name=False, use_enum_values=False, allow_inf_nan=False
    )

    @classmethod
    def __get_pydantic_core_schema__(cls, source: Any, handler: GetCoreSchemaHandler) -> CoreSchema:
        schema = handler(source)
        _make_strict(schema)
        return schema
