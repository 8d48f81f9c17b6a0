"""On-line unsupervised learning of model chains from executed samples (seed 001 §III-D).

The first sample is the first model. Each sample after it is compared with every model (role-free); its
similarities join those of the samples before it in the similarity matrix (samples x the models each was
compared with), whose histogram Otsu's method splits into low and high; the mean of the high ones is τ
(:func:`secrun.sec.otsu.high_mean`). The seed does not say whether the matrix holds the latest sample's
row alone; with one row of a handful of models Otsu's split swings from sample to sample (τ fell to 45 %
and everything merged), so the rows are kept, and τ settles on the typical similarity of a sample to its
own model as the seed's did (it "converged to approximately 72 %"). The sample is **assimilated** into its
most similar model when that similarity is at least τ, else it is a **new** model. Models more similar
to each other than τ are then merged, being likely the same manipulation. τ starts at 100 % (the seed's
Fig. 8 b) and is updated once the histogram holds two different values.

How a model takes a sample in (the seed: "updated with additional rows or columns", keeping what is seen
often) is not spelt out; here a model keeps its samples and its chain is their medoid, the sample most
similar on average to the others, so a row or column seen once does not stay in it and one seen in most
samples does. Samples may carry a tag (the action that ran): the learner never reads it; it names the
models afterwards (:meth:`OnlineLearner.models`) so that recognitions can be scored.
"""

from __future__ import annotations

from collections import Counter
from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np

from secrun.sec.chain import Sec
from secrun.sec.otsu import high_mean
from secrun.sec.recognise import JOIN, UNKNOWN, Model, comparable
from secrun.sec.similarity import RowMatch, similarity_matrix

#: τ before the similarities say anything [%] (seed 001 Fig. 8 b).
INITIAL_TAU = 100.0
#: Samples a model keeps to find its medoid from (the latest ones).
KEPT = 24
#: Models with fewer samples are not offered for recognition (the seed's models outside its grey box: one
#: sample that matched nothing is noise, two alike are a manipulation).
MIN_SAMPLES = 2


@dataclass
class LearntModel:
    """A model as it grows.

    Attributes:
        sec: its chain (the medoid of its samples).
        samples: the samples it kept (the latest :data:`KEPT`).
        tags: the tag of every sample it took in.
    """

    sec: Sec
    samples: list[Sec] = field(default_factory=list)
    tags: list[str] = field(default_factory=list)

    def take(self, sample: Sec, tag: str) -> None:
        """Assimilate one sample."""
        self.absorb([sample], [tag])

    def absorb(self, samples: Sequence[Sec], tags: Sequence[str]) -> None:
        """Take in samples (another model's, when two merge) and find the medoid again."""
        self.samples = [*self.samples, *samples][-KEPT:]
        self.tags += tags
        if len(self.samples) > 2:
            matrix = similarity_matrix(self.samples, rows=RowMatch.FREE)
            self.sec = self.samples[int(np.argmax(matrix.sum(axis=1)))]


@dataclass(frozen=True)
class Learnt:
    """What one sample did.

    Attributes:
        assimilated: True when it joined a model, False when it became one.
        model: the index of the model it is now in (before any merge).
        similarity: to its most similar model [%] (None: the first sample).
        tau: τ after it [%].
    """

    assimilated: bool
    model: int
    similarity: float | None
    tau: float


class OnlineLearner:
    """Seed 001's on-line learner (module docstring)."""

    def __init__(self, tau: float = INITIAL_TAU) -> None:
        self.tau = tau
        self.learnt: list[LearntModel] = []
        self.history: list[float] = []
        """τ after each sample [%]."""
        self.similarities: list[float] = []
        """Every sample's similarity with every model it was compared with [%]: the similarity matrix."""

    def learn(self, sample: Sec, tag: str = "") -> Learnt:
        """Take in one sample (its chain; labels play no part)."""
        sample = comparable(sample)
        if not self.learnt:
            self.learnt.append(LearntModel(sample, [sample], [tag]))
            self.history.append(self.tau)
            return Learnt(False, 0, None, self.tau)
        scores = similarity_matrix([sample], [m.sec for m in self.learnt], rows=RowMatch.FREE)[0]
        best = int(np.argmax(scores))
        self.similarities += scores.tolist()
        if len(set(self.similarities)) > 1:
            self.tau = high_mean(self.similarities)
        assimilated = bool(scores[best] >= self.tau)
        if assimilated:
            self.learnt[best].take(sample, tag)
        else:
            self.learnt.append(LearntModel(sample, [sample], [tag]))
            best = len(self.learnt) - 1
        self._merge()
        self.history.append(self.tau)
        return Learnt(assimilated, best, float(scores.max()), self.tau)

    def _merge(self) -> None:
        """Merge models more similar than τ, the one with more samples taking the other in."""
        while len(self.learnt) > 1:
            matrix = similarity_matrix([m.sec for m in self.learnt], rows=RowMatch.FREE)
            np.fill_diagonal(matrix, -1.0)
            i, j = np.unravel_index(int(np.argmax(matrix)), matrix.shape)
            if matrix[i, j] <= self.tau:
                return
            keep, gone = (i, j) if len(self.learnt[i].tags) >= len(self.learnt[j].tags) else (j, i)
            self.learnt[keep].absorb(self.learnt[gone].samples, self.learnt[gone].tags)
            del self.learnt[gone]

    def models(self, min_samples: int = MIN_SAMPLES) -> list[Model]:
        """The models with at least ``min_samples`` samples, for recognition. Each is named after the tags
        whose samples went mostly into it (``model_3`` when there are none)."""
        home: dict[str, int] = {}
        for tag in {t for m in self.learnt for t in m.tags if t}:
            counts = [m.tags.count(tag) for m in self.learnt]
            home[tag] = int(np.argmax(counts))
        out = []
        for k, model in enumerate(self.learnt):
            if len(model.tags) < min_samples:
                continue
            members = tuple(sorted(t for t, h in home.items() if h == k))
            out.append(Model(JOIN.join(members) if members else f"model_{k}", model.sec, members))
        return out

    def home(self, tag: str) -> str:
        """The name of the model (offered or not) most of ``tag``'s samples went into, or ``model_k`` when
        none did: what a recognition of that action should answer."""
        named = self.models(min_samples=0)
        counts = [m.tags.count(tag) for m in self.learnt]
        return named[int(np.argmax(counts))].name if any(counts) else UNKNOWN

    def counts(self) -> list[tuple[str, int, Counter]]:
        """Per model (every one): its name as :meth:`models` gives it, its sample count, its tags."""
        named = {id(m.sec): m.name for m in self.models(min_samples=0)}
        return [
            (named.get(id(m.sec), f"model_{k}"), len(m.tags), Counter(m.tags))
            for k, m in enumerate(self.learnt)
        ]


def learn_models(samples: Sequence[tuple[Sec, str]], tau: float = INITIAL_TAU) -> OnlineLearner:
    """A learner that has taken in ``samples`` (chain, tag) in order."""
    learner = OnlineLearner(tau)
    for sec, tag in samples:
        learner.learn(sec, tag)
    return learner


__all__ = ("INITIAL_TAU", "KEPT", "MIN_SAMPLES", "Learnt", "LearntModel", "OnlineLearner", "learn_models")
