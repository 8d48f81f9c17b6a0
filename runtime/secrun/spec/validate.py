"""From a loaded document to a model, with every pydantic error turned into a located SpecError."""

from __future__ import annotations

import types
import typing
from enum import Enum
from typing import Any, TypeVar

from pydantic import BaseModel, ValidationError
from pydantic_core import ErrorDetails

from secrun.exceptions import SpecError
from secrun.spec.source import Document, KeyPath, dotted

M = TypeVar("M", bound=BaseModel)

_TYPE_WORDS = {
    "float": "a number",
    "int": "a whole number",
    "bool": "true or false",
    "string": "a string",
    "dict": "a mapping",
    "list": "a list",
    "tuple": "a list",
    "model": "a mapping",
    "model_attributes": "a mapping",
}


def validate(doc: Document, model: type[M]) -> M:
    """Validate ``doc.data`` against ``model``.

    Raises:
        SpecError: the first problem, located (use :func:`problems` for all of them).
    """
    result = problems_or_model(doc, model)
    if isinstance(result, list):
        raise result[0]
    return result


def problems_or_model(doc: Document, model: type[M]) -> M | list[SpecError]:
    """The model, or every located problem pydantic found (sorted by position)."""
    try:
        return model.model_validate(doc.data)
    except ValidationError as exc:
        found = {}
        for err in exc.errors(include_url=False):
            located = _locate(doc, model, err)
            found.setdefault((located.line, located.col, located.code, located.message), located)
        # A value that fails a union fails each member; "expected a list" from the member it never meant to
        # be says less than the member's own complaint ("'grabbable' is not one of ..."), so drop it.
        nodes = {(line, col) for line, col, code, _ in found if code != "bad-type"}
        return [found[k] for k in sorted(found) if k[2] != "bad-type" or k[:2] not in nodes]


def _real_path(data: Any, loc: tuple[str | int, ...], missing: bool) -> KeyPath:
    """The part of pydantic's ``loc`` that exists in the data (union member and tag names dropped)."""
    path: list[str | int] = []
    node = data
    for i, seg in enumerate(loc):
        last = i == len(loc) - 1
        in_dict = isinstance(node, dict) and isinstance(seg, str) and seg in node
        in_list = isinstance(node, list) and isinstance(seg, int) and 0 <= seg < len(node)
        if in_dict or in_list:
            path.append(seg)
            node = node[seg]
        elif last and missing and isinstance(node, dict):
            path.append(seg)
    return tuple(path)


def _locate(doc: Document, model: type[BaseModel], err: ErrorDetails) -> SpecError:
    kind = err["type"]
    path = _real_path(doc.data, tuple(err["loc"]), kind == "missing")
    value = _value_at(doc.data, path)
    where = dotted(path)
    ctx = err.get("ctx") or {}
    if kind == "missing" and isinstance(err["loc"][-1], int) and isinstance(value, list):
        # A fixed-length list ([type, sensor], an [x, y, z] offset) that is too short.
        return doc.error(
            path,
            "bad-length",
            f"{where}: {_short(value)} has {len(value)} item(s); item {err['loc'][-1] + 1} is missing",
        )
    if kind == "missing":
        parent = path[:-1]
        return doc.error(
            parent, "missing-key", f"{dotted(parent)}: required key '{path[-1]}' is missing", key=bool(parent)
        )
    if kind == "extra_forbidden":
        known = _known_keys(model, path[:-1], doc.data)
        hint = f"; valid keys: {', '.join(known)}" if known else ""
        return doc.error(path, "unknown-key", f"{where}: unknown key '{path[-1]}'{hint}", key=True)
    if kind in ("enum", "literal_error"):
        choices = ctx.get("expected", "")
        return doc.error(path, "bad-value", f"{where}: {value!r} is not one of {choices}")
    if kind == "unknown_primitive":
        return doc.error(
            path,
            "unknown-primitive",
            f"{where}: {_short(value)} is not a primitive; valid: move, exert, open, close, grasp, "
            "ungrasp (written as a bare name, or a one-key mapping such as {move: above_obj1})",
        )
    if kind == "string_pattern_mismatch":
        pattern = str(ctx.get("pattern", ""))
        if "NTA" in pattern:
            return doc.error(
                path,
                "bad-row",
                f"{where}: {value!r} is not a SEC row: write N, T or A separated by spaces, e.g. 'N T T T N'",
            )
        return doc.error(path, "bad-name", f"{where}: {value!r} must be lower_snake_case (a-z, 0-9, _)")
    if kind == "value_error":
        message = str(ctx.get("error", err["msg"]))
        return doc.error(path, "bad-value", f"{where}: {message}")
    if kind in ("too_short", "too_long"):
        return doc.error(path, "bad-length", f"{where}: {err['msg'].lower()}, got {_short(value)}")
    for word, phrase in _TYPE_WORDS.items():
        if kind in (f"{word}_type", f"{word}_parsing", f"{word}_from_float"):
            return doc.error(path, "bad-type", f"{where}: expected {phrase}, got {_short(value)}")
    if kind in ("greater_than", "greater_than_equal", "less_than", "less_than_equal", "finite_number"):
        bound = err["msg"].replace("Input should be", "must be")
        return doc.error(path, "out-of-range", f"{where}: {_short(value)} is out of range: {bound}")
    return doc.error(path, "bad-value", f"{where}: {err['msg']} (got {_short(value)})")


def _short(value: Any) -> str:
    text = repr(value)
    return text if len(text) <= 60 else text[:57] + "..."


def _value_at(data: Any, path: KeyPath) -> Any:
    for seg in path:
        if isinstance(data, dict) and seg in data or isinstance(data, list) and isinstance(seg, int):
            data = data[seg]
        else:
            return None
    return data


def _known_keys(model: type[BaseModel], path: KeyPath, data: Any) -> list[str]:
    """The keys the model accepts at ``path`` (empty when it cannot tell)."""
    target = _type_at(model, path, data)
    if isinstance(target, type) and issubclass(target, BaseModel):
        return [f.alias or name for name, f in target.model_fields.items()]
    return []


def _type_at(tp: Any, path: KeyPath, data: Any) -> Any:
    for seg in path:
        tp = _unwrap(tp, seg, data)
        if tp is None:
            return None
        if isinstance(tp, type) and issubclass(tp, BaseModel):
            field = next((f for n, f in tp.model_fields.items() if (f.alias or n) == seg), None)
            if field is None:
                return None
            tp = field.annotation
        else:
            origin = typing.get_origin(tp)
            args = typing.get_args(tp)
            if origin is dict:
                tp = args[1]
            elif origin in (list, tuple):
                tp = args[0]
            else:
                return None
        data = data[seg] if isinstance(data, dict | list) else None
    return _unwrap(tp, None, data)


def _unwrap(tp: Any, seg: str | int | None, data: Any) -> Any:
    """Strip Annotated / Optional / unions, choosing the member that fits the next key or the data."""
    while True:
        origin = typing.get_origin(tp)
        if origin is typing.Annotated:
            tp = typing.get_args(tp)[0]
            continue
        if origin is typing.Union or isinstance(tp, types.UnionType):
            members = [_unwrap(a, seg, data) for a in typing.get_args(tp)]
            models = [m for m in members if isinstance(m, type) and issubclass(m, BaseModel)]
            keyed = [
                m
                for m in models
                if isinstance(data, dict) and set(data) & {f.alias or n for n, f in m.model_fields.items()}
            ]
            if isinstance(seg, str):
                keyed = [
                    m for m in models if seg in {f.alias or n for n, f in m.model_fields.items()}
                ] or keyed
            pick = (
                keyed[0]
                if keyed
                else (
                    models[0]
                    if models
                    else next((m for m in members if m is not type(None) and not _is_scalar(m)), None)
                )
            )
            return pick
        return tp


def _is_scalar(tp: Any) -> bool:
    return isinstance(tp, type) and issubclass(tp, str | int | float | bool | Enum)
