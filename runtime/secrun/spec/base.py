"""The base of every file model: unknown keys are errors, numbers are numbers, models are immutable once
loaded."""

from __future__ import annotations

from typing import Any, ClassVar

from pydantic import BaseModel, ConfigDict, GetCoreSchemaHandler, PrivateAttr
from pydantic_core import CoreSchema

from secrun.exceptions import SecrunError
from secrun.spec.source import Document, KeyPath, dotted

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


class FileModel(Model):
    """A whole file's model (a scene, a task): it keeps the loaded document, so that the checks after
    validation locate their findings in the file (``file:line:col: code: message``).

    Class attributes: ``noun`` names the file kind in an error of a model built in code (no file to point
    into); ``unlocated`` is that error's type.
    """

    noun: ClassVar[str] = "file"
    unlocated: ClassVar[type[SecrunError]] = SecrunError
    _source: Document | None = PrivateAttr(None)

    @property
    def source(self) -> Document | None:
        """The loaded file (None for a model built in code)."""
        return self._source

    def error(self, path: KeyPath, code: str, message: str, *, key: bool = False) -> SecrunError:
        """A located SpecError when the model came from a file, else an :attr:`unlocated` error naming the
        key path."""
        if self._source is not None:
            return self._source.error(path, code, message, key=key)
        return self.unlocated(f"{self.noun} {dotted(path)}: {code}: {message}")
