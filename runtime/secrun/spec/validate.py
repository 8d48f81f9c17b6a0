"""From a loaded document to a model, with every pydantic error turned into a located SpecError.

pydantic reports each error at a ``loc``: the keys and indices into the data, interleaved with the labels of
the union members it tried (``str``, ``function-after[_one_relation(), Position]``) and with keys that a
``before`` validator added (the ``to`` of the inline position in ``{move: {over: obj1}}``). An error is
located at the deepest node of the data on that path and described by the model pydantic was validating
there. Of a union's members only those that got furthest into the data speak: the others were never what
the user meant, so a misspelt key in an inline position reports the position's valid keys, not "expected a
string" for the position's name.
"""

from __future__ import annotations

import math
import re
import typing
from typing import Any, TypeVar

from pydantic import BaseModel, ValidationError
from pydantic.fields import FieldInfo
from pydantic_core import ErrorDetails

from secrun.exceptions import SpecError, SpecErrors
from secrun.spec.loc import FIELD, MEMBER, Loc, keys_of, models_under, walk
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
        SpecError: the one problem, located; :class:`SpecErrors` when there are several (it reads as the
            first, and lists them all).
    """
    result = problems_or_model(doc, model)
    if isinstance(result, list):
        raise result[0] if len(result) == 1 else SpecErrors(result)
    return result


def problems_or_model(doc: Document, model: type[M]) -> M | list[SpecError]:
    """The model, or every located problem pydantic found (sorted by position)."""
    try:
        return model.model_validate(doc.data)
    except ValidationError as exc:
        errors = _best_members(model, exc.errors(include_url=False))
        # Tied union members that each expect another type of value: one finding names them all.
        expected: dict[KeyPath, list[str]] = {}
        for err in errors:
            if (phrase := _type_phrase(err["type"])) is not None:
                path, _ = _real_path(doc.data, tuple(err["loc"]), False)
                expected.setdefault(path, []).append(phrase)
        found: dict[tuple[int, int, str, str], SpecError] = {}
        for err in errors:
            located = _locate(doc, model, err, expected)
            found.setdefault((located.line, located.col, located.code, located.message), located)
        # A type error says less than another finding at the same node (a member it never meant to be).
        nodes = {(line, col) for line, col, code, _ in found if code != "bad-type"}
        return [found[k] for k in sorted(found) if k[2] != "bad-type" or k[:2] not in nodes]


def _best_members(model: type[BaseModel], errors: list[ErrorDetails]) -> list[ErrorDetails]:
    """The errors of the union members that got furthest into the data (all of them when tied).

    A member that failed deeper (``hieght`` inside the position) fits the data better than one that failed
    at its root (the position is not a string); at the root, a value error ("'grabbable' is not one of")
    says more than a type error from a member the data never resembled.
    """
    points: list[list[tuple[Loc, str | int]]] = []
    best: dict[Loc, dict[str | int, tuple[int, int]]] = {}
    for err in errors:
        loc = tuple(err["loc"])
        _, kinds = walk(model, loc)
        mine = []
        for i, kind in enumerate(kinds):
            if kind != MEMBER:
                continue
            depth = len(loc) - i - 1
            score = (depth, 1 if depth or not _type_mismatch(err) else 0)
            scores = best.setdefault(loc[:i], {})
            scores[loc[i]] = max(scores.get(loc[i], score), score)
            mine.append((loc[:i], loc[i]))
        points.append(mine)
    return [
        err
        for err, mine in zip(errors, points, strict=True)
        if all(best[prefix][label] == max(best[prefix].values()) for prefix, label in mine)
    ]


def _type_mismatch(err: ErrorDetails) -> bool:
    """The value is not even of the member's kind (a mapping where a name goes, a list for an enum)."""
    kind = err["type"]
    scalar = isinstance(err.get("input"), str | int | float | bool)
    return kind.endswith("_type") or kind in ("enum", "literal_error") and not scalar


def _real_path(data: Any, loc: Loc, missing: bool) -> tuple[KeyPath, list[bool]]:
    """The part of pydantic's ``loc`` that exists in the data, and which of its segments do.

    Union member labels and keys a validator added are not in the data and are dropped.
    """
    path: list[str | int] = []
    present: list[bool] = []
    node = data
    for i, seg in enumerate(loc):
        last = i == len(loc) - 1
        in_dict = isinstance(node, dict) and isinstance(seg, str) and seg in node
        in_list = isinstance(node, list) and isinstance(seg, int) and 0 <= seg < len(node)
        present.append(in_dict or in_list)
        if in_dict or in_list:
            path.append(seg)
            node = node[seg]
        elif last and missing and isinstance(node, dict):
            path.append(seg)
    return tuple(path), present


def _type_phrase(kind: str) -> str | None:
    """``string_type`` -> ``a string``: the type of value an error of this kind expected, if it is one."""
    return next(
        (
            phrase
            for word, phrase in _TYPE_WORDS.items()
            if kind in (f"{word}_type", f"{word}_parsing", f"{word}_from_float")
        ),
        None,
    )


def _locate(
    doc: Document, model: type[BaseModel], err: ErrorDetails, expected: dict[KeyPath, list[str]]
) -> SpecError:
    kind = err["type"]
    loc = tuple(err["loc"])
    path, present = _real_path(doc.data, loc, kind == "missing")
    value = _value_at(doc.data, path)
    where = dotted(path)
    ctx = err.get("ctx") or {}
    if kind == "missing" and isinstance(loc[-1], int) and isinstance(value, list):
        # A fixed-length list ([type, sensor], an [x, y, z] offset) that is too short.
        return doc.error(
            path,
            "bad-length",
            f"{where}: {_short(value)} has {len(value)} item(s); item {loc[-1] + 1} is missing",
        )
    if kind == "missing":
        parent = path[:-1]
        return doc.error(
            parent, "missing-key", f"{dotted(parent)}: required key '{path[-1]}' is missing", key=bool(parent)
        )
    if kind == "extra_forbidden":
        return doc.error(path, "unknown-key", _unknown_key(model, loc, present, where), key=True)
    if kind in ("enum", "literal_error"):
        choices = ctx.get("expected", "")
        return doc.error(path, "bad-value", f"{where}: {value!r} is not one of {choices}")
    if kind == "unknown_primitive":
        # Imported here: the primitive files import the spec layer, which this module is part of.
        from secrun.spec.primitives import BARE_NAMES, PRIMITIVE_NAMES

        return doc.error(
            path,
            "unknown-primitive",
            f"{where}: {_short(value)} is not a primitive; valid: {', '.join(PRIMITIVE_NAMES)} (written as a "
            f"one-key mapping such as {{move: above_obj1}}, or, for {', '.join(BARE_NAMES)}, a bare name)",
        )
    if kind == "string_pattern_mismatch":
        pattern = str(ctx.get("pattern", ""))
        if "NTA" in pattern:
            return doc.error(
                path,
                "bad-row",
                f"{where}: {value!r} is not a SEC row: write N, T or A separated by spaces, e.g. 'N T T T N'",
            )
        # A mapping key that breaks the pattern (a position named `Above Cup`) is reported at the key.
        name = path[-1] if loc[-1] == "[key]" else value
        return doc.error(
            path,
            "bad-name",
            f"{where}: {name!r} must be lower_snake_case (a-z, 0-9, _)",
            key=loc[-1] == "[key]",
        )
    if kind == "value_error":
        message = str(ctx.get("error", err["msg"]))
        return doc.error(path, "bad-value", f"{where}: {message}")
    if kind in ("too_short", "too_long"):
        return doc.error(path, "bad-length", f"{where}: {err['msg'].lower()}, got {_short(value)}")
    if _type_phrase(kind) is not None:
        what = " or ".join(dict.fromkeys(expected.get(path, [])))
        return doc.error(path, "bad-type", f"{where}: expected {what}, got {_as_written(doc, path, value)}")
    if kind in ("greater_than", "greater_than_equal", "less_than", "less_than_equal", "finite_number"):
        bound = _allowed_range(model, loc) or err["msg"].replace("Input should be", "must be")
        return doc.error(
            path, "out-of-range", f"{where}: {_as_written(doc, path, value)} is out of range: {bound}"
        )
    return doc.error(path, "bad-value", f"{where}: {err['msg']} (got {_short(value)})")


def _unknown_key(model: type[BaseModel], loc: Loc, present: list[bool], where: str) -> str:
    """The message for an unknown key: the keys of the model it was read in; when that mapping stands for a
    key its enclosing model left out (``{move: {over: obj1, speed: 1}}`` is the move's ``to``), how to write
    the enclosing model's own keys beside it; when the key belongs to a model one of its keys holds
    (``{move: {height: 0.1}}``: a position's key), under which key it goes."""
    key = loc[-1]
    target, kinds = walk(model, loc[:-1])
    known = keys_of(target)
    message = f"{where}: unknown key '{key}'"
    if known:
        message += f"; valid keys: {', '.join(known)}"
    implied = [i for i, k in enumerate(kinds) if k == FIELD and not present[i]]
    if implied:
        i = implied[-1]
        owner, _ = walk(model, loc[:i])
        if key in keys_of(owner):
            name = _noun(owner)
            message += (
                f" ('{key}' belongs to the {name} itself: written without `{loc[i]}:`, this whole mapping is "
                f"read as its `{loc[i]}`, so give it as {{{loc[i]}: {{...}}, {key}: ...}})"
            )
            return message
    holder = next(((name, inner) for name, inner in models_under(target) if key in keys_of(inner)), None)
    if holder is not None:
        message += f" ('{key}' is a key of the {_noun(holder[1])}: it goes under `{holder[0]}:`)"
    return message


def _noun(model: type[BaseModel]) -> str:
    """A model as a message names it: ``TaskScene`` is "task scene", ``Move`` is "move"."""
    return re.sub(r"(?<=[a-z])(?=[A-Z])", " ", model.__name__).lower()


def _allowed_range(model: type[BaseModel], loc: Loc) -> str | None:
    """``allowed 0.005 to 20``: both bounds of the number at ``loc``, from the model's field or item type
    (pydantic's message names only the bound that was crossed); None when the model does not say."""
    parent, _ = walk(model, loc[:-1])
    seg = loc[-1]
    metadata: list[Any] = []
    if isinstance(parent, type) and issubclass(parent, BaseModel):
        field = next((f for n, f in parent.model_fields.items() if (f.alias or n) == seg), None)
        if field is None:
            return None
        metadata, annotation = list(field.metadata), field.annotation
    elif typing.get_origin(parent) in (list, tuple) and isinstance(seg, int):
        args = [a for a in typing.get_args(parent) if a is not Ellipsis]
        annotation = args[seg] if len(args) > 1 and seg < len(args) else args[0] if args else None
    elif typing.get_origin(parent) is dict and seg != "[key]":
        annotation = typing.get_args(parent)[1]
    else:
        return None
    while typing.get_origin(annotation) is typing.Annotated:
        annotation, *meta = typing.get_args(annotation)
        for item in meta:
            metadata += item.metadata if isinstance(item, FieldInfo) else [item]
    names = ("ge", "gt", "le", "lt")
    bounds = {name: getattr(m, name) for m in metadata for name in names if hasattr(m, name)}
    low = next((("above" if n == "gt" else "from", bounds[n]) for n in ("gt", "ge") if n in bounds), None)
    high = next((("below" if n == "lt" else "up to", bounds[n]) for n in ("lt", "le") if n in bounds), None)
    if low and high:
        if low[0] == "from" and high[0] == "up to":
            return f"allowed {_number_text(low[1])} to {_number_text(high[1])}"
        return f"allowed {low[0]} {_number_text(low[1])}, {high[0]} {_number_text(high[1])}"
    edge = low or high
    return f"allowed {edge[0]} {_number_text(edge[1])}" if edge else None


def _number_text(value: float) -> str:
    """``0.005``, ``20``: a bound as a reader writes it."""
    return f"{value:g}"


def _as_written(doc: Document, path: KeyPath, value: Any) -> str:
    """The value an error got, as the user wrote it: ``the boolean 'yes'`` (YAML 1.1 reads yes, no, on,
    off as booleans), ``the string '0.1'`` (a quoted number), ``nothing`` (an empty value), ``1e999``
    rather than ``inf``, and ``010 (read as 8)`` where YAML 1.1 reads a number other than it looks."""
    written = doc.scalars.get(path, "")
    shown = written if len(written) <= 40 else written[:37] + "..."
    if isinstance(value, bool):
        return f"the boolean {shown or str(value).lower()!r}"
    if value is None:
        return f"null ({shown})" if written else "nothing (an empty value)"
    if isinstance(value, str) and _decimal(value) is not None:
        quoted = written[:1] in ("'", '"')
        return f"the string {shown if quoted else _short(value)}" + (
            " (a number in quotes is text: remove the quotes)" if quoted else ""
        )
    if isinstance(value, int | float) and written and written != repr(value):
        same = not math.isfinite(value) or _decimal(written) == value
        return shown if same else f"{shown} (read as {_short(value)})"
    return _short(value)


#: A number written in decimal digits: ``2``, ``-0.5``, ``1_000``, ``1e-3``, ``.5``.
_DECIMAL = re.compile(r"[-+]?(?:[0-9][0-9_]*(?:\.[0-9_]*)?|\.[0-9][0-9_]*)(?:[eE][-+]?[0-9]+)?")


def _decimal(text: str) -> float | None:
    """The number ``text`` writes in decimal digits, else None (``nan``, ``0x10`` and words are not)."""
    if not _DECIMAL.fullmatch(text.strip()):
        return None
    try:
        return float(text.replace("_", ""))
    except ValueError:
        return None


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
