"""Seed 000's library memory and structural bootstrapping (Algorithm 1): a folder of action models that
grows by accommodation (a new model) or assimilation (new descriptors for a known one).

Adding an action (:meth:`Memory.learn`, an :class:`~secrun.sec.encoder.Encoding`) compares its chain with
every model's (:func:`secrun.sec.similarity_matrix`, role-aware ``RowMatch.LABELS`` when the chain's rows
carry roles, the role-free ``FREE`` otherwise):

- below τ_E (``type_similar``, default :data:`~secrun.sec.TYPE_SIMILAR` = 65 %) against every model it is
  a new action: **accommodated**, stored whole as a new model;
- otherwise it is type-similar to the best model and **assimilated** into it: each of its events is paired
  with the model's event (the similarity's row correspondence and column pairing; an event left unpaired
  goes with the model's event of the same row and transition, and one with neither is kept in the model's
  ``extra`` list), and of each descriptor only what the model does not hold yet is kept, beside what it
  holds (seed 000: an entry turns into a tuple (d^a1, d^a2)).

When a descriptor is new (τ_d of Algorithm 1; None, as an action file's d2..d4 are, is never new):

| descriptor | the same as a stored one when |
|---|---|
| d1 objects | the same roles and the same object names (or no names: an action file's d1) |
| d2 pose | positions within :data:`POSE_DISTANCE` and orientations within :data:`POSE_ANGLE` of each other |
| d3 trajectory | the cosine of the DMP weights (seed 000 eq. (5)) is at least :data:`SAME_TRAJECTORY` |
| d4 wrench | forces within :data:`FORCE_DIFFERENCE` and torques within :data:`TORQUE_DIFFERENCE` |

The files (docs/sec.md §5), and the models they hold, are :mod:`secrun.sec.library_files`'s; their names
are importable from here too.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from secrun.sec.chain import Sec
from secrun.sec.derivative import Event
from secrun.sec.encoder import Descriptors, Encoding
from secrun.sec.library_files import (
    DESCRIPTORS,
    FORMAT,
    INDEX,
    VERSION,
    LibraryError,
    Model,
    ModelEvent,
    Variant,
    event_record,
    plain,
    read_models,
    write_index,
    write_model,
)
from secrun.sec.pair import Pair
from secrun.sec.similarity import TYPE_SIMILAR, RowMatch, similarity, similarity_matrix
from secrun.sec.trajectory import SAME_TRAJECTORY
from secrun.spec import Role

#: τ_d for poses: relative positions closer than this are the same [m].
POSE_DISTANCE = 0.02
#: τ_d for poses: orientations closer than this angle are the same [rad] (15°).
POSE_ANGLE = 0.26
#: τ_d for wrenches: forces closer than this are the same [N].
FORCE_DIFFERENCE = 2.0
#: τ_d for wrenches: torques closer than this are the same [N m].
TORQUE_DIFFERENCE = 0.2


@dataclass(frozen=True)
class Learned:
    """What :meth:`Memory.learn` did with one input.

    Attributes:
        source: the input.
        accommodated: True when it became a new model, False when assimilated into ``model``.
        model: the model it is now part of.
        best: the most similar model before it was added (None: the memory was empty).
        similarity: its similarity to ``best`` [%] (None: the memory was empty).
        added: per descriptor name, how many new variants were stored (assimilation).
        files: the files written, in order.
        type_similar: τ_E it was decided by [%].
    """

    source: str
    accommodated: bool
    model: str
    best: str | None
    similarity: float | None
    added: dict[str, int]
    files: tuple[Path, ...]
    type_similar: float = TYPE_SIMILAR

    def __str__(self) -> str:
        wrote = ", ".join(str(f) for f in self.files)
        if self.best is None:
            return f"{self.source}: accommodated as {self.model} (the library was empty); wrote {wrote}"
        if self.accommodated:
            why = f"most similar: {self.best}, {self.similarity:.1f} % < {self.type_similar:g} %"
            return f"{self.source}: accommodated as {self.model} ({why}); wrote {wrote}"
        new = ", ".join(f"{d} {n}" for d, n in self.added.items() if n)
        kept = f"new descriptors: {new}" if new else "no new descriptors"
        why = f"{self.similarity:.1f} % >= {self.type_similar:g} %"
        return f"{self.source}: assimilated into {self.model} ({why}); {kept}; wrote {wrote}"


# -- comparing descriptors ------------------------------------------------------------------------------


def _same(kind: str, a: Any, b: Any) -> bool:
    """Whether the new value ``b`` of one descriptor is the stored ``a`` (the table in the module
    docstring)."""
    if kind == "objects":  # roles alone (an action file's) say nothing new of the objects
        return bool(a["roles"] == b["roles"] and (b["objects"] is None or a["objects"] == b["objects"]))
    if kind == "trajectory":
        return a.cosine(b) >= SAME_TRAJECTORY
    x, y = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    if kind == "pose":
        return bool(np.linalg.norm(x[:3] - y[:3]) <= POSE_DISTANCE and _angle(x[3:], y[3:]) <= POSE_ANGLE)
    return bool(
        np.linalg.norm(x[:3] - y[:3]) <= FORCE_DIFFERENCE
        and np.linalg.norm(x[3:] - y[3:]) <= TORQUE_DIFFERENCE
    )


def _angle(first: np.ndarray, second: np.ndarray) -> float:
    """The angle [rad] between two orientations given as rotation vectors (a turn by π either way is one)."""

    def quaternion(r: np.ndarray) -> np.ndarray:
        angle = float(np.linalg.norm(r))
        axis = r / angle if angle > 0 else np.zeros(3)
        return np.concatenate([[np.cos(angle / 2)], np.sin(angle / 2) * axis])

    return float(2 * np.arccos(min(1.0, abs(float(quaternion(first) @ quaternion(second))))))


def _values(descriptors: Descriptors) -> dict[str, Any]:
    """A descriptor set by its names in the files (None where not known)."""
    objects = {"roles": list(descriptors.roles), "objects": list(descriptors.objects or []) or None}
    return {
        "objects": objects,
        "pose": _rounded(descriptors.pose),
        "trajectory": descriptors.trajectory,
        "wrench": _rounded(descriptors.wrench),
    }


def _rounded(values: tuple[float, ...] | None) -> list[float] | None:
    """Six numbers as the files keep them: 1 µm, 1 µrad, 1 µN."""
    return [round(v, 6) for v in values] if values is not None else None


def _uses_roles(sec: Sec) -> bool:
    roles = {r.value for r in Role}
    return bool(sec.pairs) and all(p.first in roles and p.second in roles for p in sec.pairs)


# -- the memory -----------------------------------------------------------------------------------------


class Memory:
    """A library memory in a folder (made when first written, in a folder that exists). Read with
    ``Memory(folder)``.

    Attributes:
        folder: where its files are.
        models: the models, in the order they were accommodated.
        type_similar: τ_E [%].
    """

    def __init__(self, folder: str | Path, *, type_similar: float = TYPE_SIMILAR) -> None:
        """Reads the folder's models (none when it does not exist yet).

        Raises:
            LibraryError: a file that is not a model of this format, an index naming a missing model.
        """
        self.folder = Path(folder)
        self.type_similar = type_similar
        self.models: list[Model] = read_models(self.folder)

    def learn(self, encoding: Encoding) -> Learned:
        """Adds one action by seed 000's Algorithm 1 and writes the files that changed (module docstring).

        Raises:
            LibraryError: a file cannot be written.
        """
        source = encoding.source or encoding.name
        if not self.models:
            return self._accommodate(encoding, source, None, None)
        chains = [m.sec for m in self.models]
        rows = RowMatch.LABELS if _uses_roles(encoding.sec) else RowMatch.FREE
        scores = similarity_matrix([encoding.sec], chains, rows=rows)[0]
        best = int(np.argmax(scores))
        score = float(scores[best])
        if score < self.type_similar:
            return self._accommodate(encoding, source, self.models[best].name, score)
        model = self.models[best]
        added = self._assimilate(model, encoding, source, rows)
        model.sources.append(source)
        files = (write_model(self.folder, model), write_index(self.folder, self.models, self.type_similar))
        return Learned(source, False, model.name, model.name, score, added, files, self.type_similar)

    def _accommodate(self, encoding: Encoding, source: str, best: str | None, score: float | None) -> Learned:
        taken = {m.name for m in self.models}
        stem = re.sub(r"[^A-Za-z0-9_.]+", "_", encoding.name or "action").strip("._") or "action"
        name, n = stem, 2
        while name in taken:
            name, n = f"{stem}-{n}", n + 1
        events = []
        for encoded in encoding.events:
            event = _model_event(encoded.event)
            for kind, value in _values(encoded.descriptors).items():
                if value is not None:
                    event.variants[kind].append(Variant(value, source))
            events.append(event)
        model = Model(name, encoding.sec.named(name), events, [source])
        self.models.append(model)
        files = (write_model(self.folder, model), write_index(self.folder, self.models, self.type_similar))
        return Learned(source, True, name, best, score, {}, files, self.type_similar)

    def _assimilate(self, model: Model, encoding: Encoding, source: str, rows: RowMatch) -> dict[str, int]:
        """Stores the descriptors of each event of ``encoding`` that its model event lacks; returns how many
        of each kind."""
        result = similarity(encoding.sec, model.sec, rows=rows)
        partner = dict(result.rows)
        columns = dict(result.columns)  # transition into column i + 1 -> the model's into j + 1
        added = dict.fromkeys(DESCRIPTORS, 0)
        for encoded in encoding.events:
            event = encoded.event
            target = self._partner(model, event, partner.get(event.pair), columns.get(event.column - 1))
            values = _values(encoded.descriptors)
            if target is None:
                extra = {k: plain(v) for k, v in values.items() if v is not None}
                record = event_record(event.pair, event.column, _transition(event))
                model.extra.append({**record, "source": source, **extra})
                continue
            for kind, value in values.items():
                held = target.variants[kind]
                if value is not None and not any(_same(kind, v.value, value) for v in held):
                    held.append(Variant(value, source))
                    added[kind] += 1
        return added

    @staticmethod
    def _partner(model: Model, event: Event, pair: Pair | None, column: int | None) -> ModelEvent | None:
        """The model's event that ``event`` corresponds to (module docstring), or None."""
        if pair is None:
            return None
        transition = _transition(event)
        same = [e for e in model.events if e.pair == pair and e.transition == transition]
        aligned = [e for e in same if column is not None and e.column == column + 1]
        if aligned:
            return aligned[0]
        return min(same, key=lambda e: abs(e.column - event.column), default=None)


def _transition(event: Event) -> str:
    """``"NT"``: the event's values before and after."""
    return event.before.value + event.after.value


def _model_event(event: Event) -> ModelEvent:
    return ModelEvent(event.pair, event.column, _transition(event))


__all__ = (
    "DESCRIPTORS",
    "FORCE_DIFFERENCE",
    "FORMAT",
    "INDEX",
    "POSE_ANGLE",
    "POSE_DISTANCE",
    "TORQUE_DIFFERENCE",
    "VERSION",
    "Learned",
    "LibraryError",
    "Memory",
    "Model",
    "ModelEvent",
    "Variant",
)
