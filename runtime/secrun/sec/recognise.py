"""Naming a manipulation: its chain against model chains, role-free, with an Unknown class (seed 001 §III-F,
§IV-B).

The models are chains whose labels mean nothing across scenes (segment ids), so they are compared the
paper's way (:data:`~secrun.sec.similarity.RowMatch.FREE`). An action library gives one model per distinct
role-free chain (:func:`library_models`): actions whose chains are the same but for their labels (push,
poke, cut and stir: one row N T N; put_on, put_in and take_down) cannot be told apart without roles or
object knowledge, and are one model named after all of them, as the seed's learning merged cutting and
chopping. A chain is recognised as its most similar model when that similarity is at least τ, else it is
:data:`UNKNOWN`.

τ, when not learnt (:mod:`secrun.sec.learning`), is found as the learning finds it (seed 001 §III-D): the
mean of the similarities Otsu's method (:mod:`secrun.sec.otsu`) calls high, in the histogram of the
models' similarity matrix, each model with itself included (the similarity of a chain that is its model),
together with the similarities of the chains to be recognised: :func:`recognition_threshold`. Otsu's
split itself would be too low a bar: the models' own cross similarities (pick_place and push_to are 79 %
alike) fill the high class, and a chain of an action missing from the library would pass as its nearest.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from secrun.sec.chain import Sec
from secrun.sec.otsu import high_mean
from secrun.sec.similarity import RowMatch, similarity_matrix

#: Changing rows a chain is compared on at most: the role-free correspondence tries every one-to-one map
#: of rows (8 against 8 is 40,320 of them, the most :mod:`secrun.sec.spatial` tries).
MOST_ROWS = 8
#: The label of a chain like no model.
UNKNOWN = "Unknown"
#: Joins the names of the actions one model stands for.
JOIN = "/"


@dataclass(frozen=True)
class Model:
    """A model chain.

    Attributes:
        name: what it is recognised as (``push/poke/cut/stir`` for several actions of one chain).
        sec: its chain (role-free: labels play no part).
        members: the actions it stands for.
    """

    name: str
    sec: Sec
    members: tuple[str, ...]


@dataclass(frozen=True)
class Recognition:
    """What a chain was recognised as.

    Attributes:
        label: the model's name, or :data:`UNKNOWN`.
        similarity: to the most similar model [%].
        best: the most similar model's name (also when Unknown).
        threshold: τ it was decided by [%].
    """

    label: str
    similarity: float
    best: str
    threshold: float

    @property
    def known(self) -> bool:
        return self.label != UNKNOWN


def library_models(chains: Sequence[Sec]) -> list[Model]:
    """One model per distinct role-free chain of ``chains`` (an action library), named after the actions
    it stands for in their order."""
    if not chains:
        return []
    matrix = similarity_matrix(list(chains), rows=RowMatch.FREE)
    groups: list[list[int]] = []
    for i in range(len(chains)):
        home = next((g for g in groups if np.isclose(matrix[i, g[0]], 100.0)), None)
        if home is None:
            groups.append([i])
        else:
            home.append(i)
    return [
        Model(JOIN.join(chains[i].name for i in g), chains[g[0]], tuple(chains[i].name for i in g))
        for g in groups
    ]


def comparable(chain: Sec, most: int = MOST_ROWS) -> Sec:
    """``chain``'s core, cut to its ``most`` busiest rows (most changes first, then in row order) when it
    has more: a stream that caught that many changing rows is far from every model in any case."""
    core = chain.core()
    if len(core.pairs) <= most:
        return core
    changes = [sum(a != b for a, b in zip(r, r[1:], strict=False)) for r in core.rows]
    keep = sorted(range(len(core.rows)), key=lambda i: (-changes[i], i))[:most]
    return core.select(core.pairs[i] for i in keep).compressed()


def similarities(chains: Sequence[Sec], models: Sequence[Model]) -> np.ndarray:
    """Role-free similarity [%] of every chain (rows) with every model (columns)."""
    if not chains or not models:
        return np.zeros((len(chains), len(models)))
    return similarity_matrix(
        [comparable(c) for c in chains], [comparable(m.sec) for m in models], rows=RowMatch.FREE
    )


def recognition_threshold(models: Sequence[Model], scores: np.ndarray | None = None) -> float:
    """τ: the mean of the high similarities by Otsu's method over the models' similarity matrix (diagonal
    included) and ``scores``, the similarities of the chains to recognise with the models [%]."""
    own = similarity_matrix([comparable(m.sec) for m in models], rows=RowMatch.FREE)
    values = [own[np.triu_indices(len(models))]]
    if scores is not None:
        values.append(np.asarray(scores, dtype=float).ravel())
    return high_mean(np.concatenate(values))


def decide(scores: np.ndarray, models: Sequence[Model], threshold: float) -> Recognition:
    """The recognition of one chain from its similarities with ``models`` (first of equal best wins)."""
    best = int(np.argmax(scores))
    value = float(scores[best])
    label = models[best].name if value >= threshold else UNKNOWN
    return Recognition(label, value, models[best].name, threshold)


def recognise(chain: Sec, models: Sequence[Model], threshold: float) -> Recognition:
    """``chain`` recognised against ``models`` with τ = ``threshold`` [%].

    Raises:
        ValueError: no models.
    """
    if not models:
        raise ValueError("recognition needs at least one model")
    return decide(similarities([chain], models)[0], models, threshold)


def model_of(action: str, models: Sequence[Model]) -> str:
    """The name of the model an action belongs to, or :data:`UNKNOWN` when none stands for it."""
    return next((m.name for m in models if action in m.members), UNKNOWN)


__all__ = (
    "JOIN",
    "MOST_ROWS",
    "UNKNOWN",
    "Model",
    "Recognition",
    "comparable",
    "decide",
    "library_models",
    "model_of",
    "recognise",
    "recognition_threshold",
    "similarities",
)
