"""The library memory on disk (docs/sec.md §5): a folder with ``index.json``, which lists the models, and
one ``<name>.json`` per model: its chain, the inputs it was learnt from, and per event every variant of each
descriptor with the input it came from.

This module holds what the files hold (:class:`Model`, :class:`ModelEvent`, :class:`Variant`) and reads and
writes them; how a memory grows is :mod:`secrun.sec.memory`'s.
"""

from __future__ import annotations

import json
import re
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from secrun.exceptions import SecrunError
from secrun.sec.chain import Sec
from secrun.sec.pair import Pair
from secrun.sec.trajectory import Trajectory

__all__ = (
    "DESCRIPTORS",
    "FORMAT",
    "INDEX",
    "VERSION",
    "LibraryError",
    "Model",
    "ModelEvent",
    "Variant",
    "event_record",
    "plain",
    "read_models",
    "write_index",
    "write_model",
)

#: The memory's format, written into every file.
FORMAT, VERSION = "secrun-library", 1
INDEX = "index.json"
#: The descriptors, by their names in the files: seed 000's d1..d4.
DESCRIPTORS = ("objects", "pose", "trajectory", "wrench")


class LibraryError(SecrunError):
    """A library memory folder that cannot be read or written: a file that is not a model of this format,
    an index that names a missing model. The message names the file."""


@dataclass
class Variant:
    """One descriptor as an input gave it.

    Attributes:
        value: the descriptor: d1 ``{"roles": [..], "objects": [..] | None}``, d2 and d4 a list of six
            numbers, d3 a :class:`Trajectory`.
        source: the input it came from.
    """

    value: Any
    source: str


@dataclass
class ModelEvent:
    """An event of a model's chain and every variant of its descriptors that the memory holds."""

    pair: Pair
    column: int
    transition: str
    variants: dict[str, list[Variant]] = field(default_factory=lambda: {d: [] for d in DESCRIPTORS})


@dataclass
class Model:
    """One action the memory knows: its chain E and the descriptors A, with every variant assimilated.

    Attributes:
        name: the model's name (the first action learnt into it), also its file's stem.
        sec: the chain (a core: no dont_care, no static rows).
        events: its events, column by column.
        sources: every input learnt into it, in order.
        extra: events of assimilated inputs the model's chain lacks (no row with that transition), with
            their descriptors, kept so nothing observed is lost.
    """

    name: str
    sec: Sec
    events: list[ModelEvent]
    sources: list[str]
    extra: list[dict[str, Any]] = field(default_factory=list)


def read_models(folder: Path) -> list[Model]:
    """The models ``folder`` holds, in the index's order (none when it has no index yet).

    Raises:
        LibraryError: a file that is not a model of this format, an index naming a missing model.
    """
    if folder.exists() and not folder.is_dir():
        raise LibraryError(f"{folder}: a file, not a library memory's folder")
    index = folder / INDEX
    if not index.is_file():
        return []
    models = []
    for entry in _read(index).get("models", []):
        path = folder / str(entry.get("file", ""))
        data = _read(path)
        try:
            models.append(_model_from(data))
        except (KeyError, TypeError, ValueError, SecrunError) as err:
            raise LibraryError(f"{path}: not a model of the library memory ({err})") from err
    return models


def write_model(folder: Path, model: Model) -> Path:
    """Writes ``model``'s file into ``folder``; returns its path."""
    path = folder / f"{model.name}.json"
    record = {
        "format": FORMAT,
        "version": VERSION,
        "model": model.name,
        "sources": model.sources,
        "chain": {str(p): " ".join(r) for p, r in zip(model.sec.pairs, model.sec.rows, strict=True)},
        "events": [
            {
                **event_record(e.pair, e.column, e.transition),
                **{k: [_variant_record(v) for v in vs] for k, vs in e.variants.items()},
            }
            for e in model.events
        ],
        "extra": model.extra,
    }
    _write(path, record)
    return path


def write_index(folder: Path, models: Sequence[Model], type_similar: float) -> Path:
    """Writes the index of ``models``, learnt with τ_E ``type_similar`` [%], into ``folder``; returns its
    path."""
    path = folder / INDEX
    record = {
        "format": FORMAT,
        "version": VERSION,
        "type_similar": type_similar,
        "models": [{"model": m.name, "file": f"{m.name}.json", "sources": m.sources} for m in models],
    }
    _write(path, record)
    return path


def event_record(pair: Pair, column: int, transition: str) -> dict[str, Any]:
    """An event as the files write it: its row, its column counted from 1, its transition."""
    return {"pair": str(pair), "column": column + 1, "transition": transition}


def _variant_record(variant: Variant) -> dict[str, Any]:
    return {"source": variant.source, "value": plain(variant.value)}


def plain(value: Any) -> Any:
    """A descriptor's value as JSON holds it (a trajectory as its dict)."""
    return value.as_dict() if isinstance(value, Trajectory) else value


#: A list of plain values (numbers, short strings, null), which json.dumps(indent=2) spreads one per line.
_SCALAR = r'(?:-?[\d.e+-]+|"[^"\n]*"|null|true|false)'
_FLAT_LIST = re.compile(rf"\[\s+((?:{_SCALAR},\s+)*{_SCALAR})\s+\]")


def _write(path: Path, record: Mapping[str, Any]) -> None:
    text = json.dumps(record, indent=2)
    text = _FLAT_LIST.sub(lambda m: "[" + re.sub(r",\s+", ", ", m.group(1)) + "]", text)
    if not path.parent.is_dir() and not path.parent.parent.is_dir():
        raise LibraryError(
            f"{path.parent}: cannot make the library memory's folder: its folder does not exist"
        )
    try:
        path.parent.mkdir(exist_ok=True)
        path.write_text(text + "\n")
    except OSError as err:
        raise LibraryError(f"{path}: cannot write the library memory: {err.strerror or err}") from err


def _read(path: Path) -> dict[str, Any]:
    try:
        data = json.loads(path.read_text())
    except OSError as err:
        raise LibraryError(f"{path}: cannot read the library memory: {err.strerror or err}") from err
    except ValueError as err:
        raise LibraryError(f"{path}: not a library memory file (not JSON: {err})") from err
    if not isinstance(data, dict) or data.get("format") != FORMAT or data.get("version") != VERSION:
        raise LibraryError(f"{path}: not a library memory file of format {FORMAT} version {VERSION}")
    return data


def _model_from(data: Mapping[str, Any]) -> Model:
    name = str(data["model"])
    sec = Sec.of(dict(data["chain"]), name=name)
    events = []
    for record in data["events"]:
        model_event = ModelEvent(
            Pair.parse(record["pair"]), int(record["column"]) - 1, str(record["transition"])
        )
        for kind in DESCRIPTORS:
            for v in record.get(kind, []):
                value = Trajectory.from_dict(v["value"]) if kind == "trajectory" else v["value"]
                model_event.variants[kind].append(Variant(value, str(v["source"])))
        events.append(model_event)
    return Model(name, sec, events, list(data["sources"]), list(data.get("extra", [])))
