"""Following pydantic's error ``loc`` through a model's types.

A ``loc`` interleaves the keys and indices into the data with the labels of the union members pydantic tried
(``str``, ``function-after[_one_relation(), Position]``); :func:`walk` tells which segment is which and what
type was being validated at each, so that :mod:`secrun.spec.validate` can locate and describe an error.
"""

from __future__ import annotations

import re
import types
import typing
from enum import Enum
from typing import Any

from pydantic import BaseModel, Tag
from pydantic.fields import FieldInfo

#: Where pydantic reports an error: keys and indices into the data, and the union member labels between them.
Loc = tuple[str | int, ...]

#: How a segment of pydantic's loc was read by :func:`walk`.
FIELD, KEY, ITEM, MEMBER, LOST = "field", "key", "item", "member", "lost"


def models_under(tp: Any) -> list[tuple[str, type[BaseModel]]]:
    """(key, model) for each key of a model whose value may be a model (a union member included)."""
    out = []
    for name, field in _fields_of(tp):
        plain = _plain(field.annotation)
        members = [m for m, _ in _members(plain) or [(plain, [])]]
        out += [(name, m) for m in members if isinstance(m, type) and issubclass(m, BaseModel)]
    return out


def keys_of(tp: Any) -> list[str]:
    """The keys a model accepts (empty when ``tp`` is no model)."""
    return [name for name, _ in _fields_of(tp)]


def _fields_of(tp: Any) -> list[tuple[str, FieldInfo]]:
    if isinstance(tp, type) and issubclass(tp, BaseModel):
        return [(f.alias or name, f) for name, f in tp.model_fields.items()]
    return []


def walk(model: type[BaseModel], loc: Loc) -> tuple[Any, list[str]]:
    """Follow pydantic's ``loc`` through the model's types.

    Returns:
        The type validated at the end of ``loc`` (None once it cannot tell), and how each segment was read:
        a model's field, a mapping's key, a list's item, a union member's label, or lost.
    """
    tp: Any = model
    kinds: list[str] = []
    for seg in loc:
        tp = _plain(tp)
        members = _members(tp)
        if members is not None:
            tp = _member_named(members, seg) if isinstance(seg, str) else None
            kinds.append(MEMBER if tp is not None else LOST)
        elif isinstance(tp, type) and issubclass(tp, BaseModel):
            field = next((f for n, f in tp.model_fields.items() if (f.alias or n) == seg), None)
            tp = field.annotation if field is not None else None
            kinds.append(FIELD if field is not None else LOST)
        elif typing.get_origin(tp) is dict:
            key, item = typing.get_args(tp)
            tp = key if seg == "[key]" else item
            kinds.append(KEY)
        elif typing.get_origin(tp) in (list, tuple) and isinstance(seg, int):
            args = [a for a in typing.get_args(tp) if a is not Ellipsis]
            tp = args[seg] if len(args) > 1 and seg < len(args) else args[0] if args else None
            kinds.append(ITEM)
        else:
            tp = None
            kinds.append(LOST)
    return _plain(tp), kinds


def _plain(tp: Any) -> Any:
    """``tp`` without Annotated, and an optional ``X | None`` as ``X`` (pydantic labels neither in a loc)."""
    while True:
        if typing.get_origin(tp) is typing.Annotated:
            tp = typing.get_args(tp)[0]
            continue
        members = _union_args(tp)
        real = [m for m in members if m is not type(None)]
        if members and len(real) == 1:
            tp = real[0]
            continue
        return tp


def _union_args(tp: Any) -> tuple[Any, ...]:
    if typing.get_origin(tp) is typing.Union or isinstance(tp, types.UnionType):
        return typing.get_args(tp)
    return ()


def _members(tp: Any) -> list[tuple[Any, list[str]]] | None:
    """A union's members (each without Annotated) with the names a loc may label it by; None: no union."""
    args = _union_args(tp)
    if not args:
        return None
    out = []
    for arg in args:
        names = []
        while typing.get_origin(arg) is typing.Annotated:
            base, *meta = typing.get_args(arg)
            names += [m.tag for m in meta if isinstance(m, Tag)]
            arg = base
        origin = typing.get_origin(arg)
        if isinstance(arg, type):
            names.append(arg.__name__)
        elif origin is not None:
            names.append(getattr(origin, "__name__", str(origin)))
        out.append((arg, names))
    return out


def _member_named(members: list[tuple[Any, list[str]]], label: str) -> Any:
    """The member a loc label names: by tag or type name (``str``, ``move``), a generic by its origin
    (``tuple[...]``), or a model or enum named inside a validator's label (``function-after[.., Position]``).
    """
    for member, names in members:
        if label in names:
            return member
    for member, names in members:
        if any(label.startswith(f"{name}[") for name in names):
            return member
    for member, names in members:
        named = isinstance(member, type) and issubclass(member, BaseModel | Enum)
        if named and any(re.search(rf"\b{re.escape(n)}\b", label) for n in names):
            return member
    return None
