"""Seed 001's parser: a long chain into the manipulations it holds, each named against model chains.

The steps, each its own module:

1. the chain low-pass filtered (:func:`secrun.sec.decompose.low_pass`), every row of it: the seed filters
   the manipulator's rows once it is known, but label noise breaks the hand's own blocks (an ``N, A, T``
   where its id switched as it touched a cup is no ``[N, T]``), and a cup moved often then outweighs it;
2. the manipulator, by Algorithm 1 on the filtered chain (:mod:`secrun.sec.manipulator`), and the
   fragments along its rows (:mod:`secrun.sec.decompose`);
3. per fragment its primary and secondary objects and every hypothesis of parallel streams
   (:mod:`secrun.sec.streams`);
4. each stream's chain against the models, role-free, Unknown below τ (:mod:`secrun.sec.recognise`); of a
   fragment's hypotheses the one whose streams are on average most similar to their best models is kept
   (the one-stream hypothesis when equal), among those whose every stream is recognised: a split that
   names one part and leaves the rest Unknown is no better explanation than one unknown manipulation.

τ is given (learnt, :mod:`secrun.sec.learning`) or, when not, found by Otsu's method over the models'
similarities and those of the one-stream hypotheses
(:func:`secrun.sec.recognise.recognition_threshold`). Nothing
here reads the chain's ground truth (its ``names`` and ``steps``); :mod:`secrun.sec.evaluation` does.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from secrun.sec.chain import Sec
from secrun.sec.decompose import LOW_PASS, Fragment, decompose, low_pass
from secrun.sec.long_chain import LongChain
from secrun.sec.manipulator import Manipulator, estimate_manipulator
from secrun.sec.recognise import Model, Recognition, decide, recognition_threshold, similarities
from secrun.sec.streams import Stream, stream_hypotheses


@dataclass(frozen=True)
class ParsedFragment:
    """One fragment as parsed.

    Attributes:
        fragment: where it is.
        primary: its primary object's segment id.
        secondary: its secondary objects' segment ids.
        streams: the kept hypothesis: each stream with its recognition, most similar first.
        hypotheses: how many hypotheses were weighed.
    """

    fragment: Fragment
    primary: str
    secondary: tuple[str, ...]
    streams: tuple[tuple[Stream, Recognition], ...]
    hypotheses: int

    @property
    def label(self) -> str:
        """The label of its best recognised stream."""
        return self.streams[0][1].label

    @property
    def recognition(self) -> Recognition:
        return self.streams[0][1]


@dataclass(frozen=True)
class Parse:
    """A long chain parsed.

    Attributes:
        raw: the chain as given.
        chain: the chain low-pass filtered (the fragments' columns are this chain's).
        manipulator: the estimate and its per-segment probabilities.
        fragments: in time order.
        threshold: τ [%].
        threshold_given: True when τ was given (learnt), False when Otsu's method found it here.
        models: the models recognised against.
    """

    raw: LongChain
    chain: LongChain
    manipulator: Manipulator
    fragments: tuple[ParsedFragment, ...]
    threshold: float
    threshold_given: bool
    models: tuple[Model, ...]


def parse(
    chain: LongChain,
    models: Sequence[Model],
    *,
    threshold: float | None = None,
    min_duration: float = LOW_PASS,
) -> Parse:
    """The manipulations of ``chain`` recognised against ``models`` (module docstring).

    Args:
        chain: the long chain (:func:`secrun.sec.long_chain.read_long_chain`).
        models: the model chains (:func:`secrun.sec.recognise.library_models`, or learnt ones).
        threshold: τ [%]; None: Otsu's method.
        min_duration: the low-pass filter's shortest value [s].

    Raises:
        ValueError: no models, or a chain without rows.
    """
    if not models:
        raise ValueError("parsing needs at least one model to recognise against")
    filtered = low_pass(chain, min_duration)
    manipulator = estimate_manipulator(filtered.sec, filtered.durations())
    weighed = []
    for fragment in decompose(filtered, manipulator.segment, chain):
        hypotheses = stream_hypotheses(filtered, fragment, manipulator.segment)
        scores = similarities([s.sec for h in hypotheses for s in h], models)
        bounds = np.cumsum([0, *(len(h) for h in hypotheses)])
        weighed.append(
            (fragment, hypotheses, [scores[a:b] for a, b in zip(bounds, bounds[1:], strict=False)])
        )
    given = threshold is not None
    if threshold is None:
        single = [rows for *_, per in weighed for rows in per if len(rows) == 1]
        threshold = recognition_threshold(models, np.concatenate(single) if single else None)
    parsed = []
    for fragment, hypotheses, per in weighed:
        choice = _choose(per, threshold)
        named = [
            (s, decide(r, models, threshold)) for s, r in zip(hypotheses[choice], per[choice], strict=True)
        ]
        named.sort(key=lambda sr: -sr[1].similarity)
        primary = hypotheses[choice][0].primary
        secondary = tuple(x for s in hypotheses[choice] for x in s.secondary)
        parsed.append(ParsedFragment(fragment, primary, secondary, tuple(named), len(hypotheses)))
    return Parse(chain, filtered, manipulator, tuple(parsed), float(threshold), given, tuple(models))


def _choose(per: Sequence[np.ndarray], threshold: float) -> int:
    """The hypothesis kept: of those whose every stream is recognised (its best similarity at least τ),
    the one of highest mean best similarity; when none is, the best one-stream hypothesis (splitting off a
    known part would hide an unknown manipulation). Ties: the first (one stream before several)."""
    best = [rows.max(axis=1) for rows in per]
    recognised = [k for k, b in enumerate(best) if (b >= threshold).all()]
    pool = recognised or [k for k, b in enumerate(best) if len(b) == 1] or list(range(len(best)))
    return max(pool, key=lambda k: (float(best[k].mean()), -k))


def sample_chain(chain: LongChain, *, min_duration: float = LOW_PASS) -> Sec:
    """The chain of one executed manipulation, to learn a model from, with the rows a stream of the parser
    would have: the chain filtered, its rows that never change dropped, and the manipulator's rows
    (Algorithm 1) with things it never touches left out (:func:`secrun.sec.streams.stream_chain`).

    Raises:
        ValueError: a chain without rows.
    """
    filtered = low_pass(chain, min_duration)
    manipulator = estimate_manipulator(filtered.sec, filtered.durations()).segment
    sec = filtered.sec
    rows = [
        p
        for p, r in zip(sec.pairs, sec.rows, strict=True)
        if manipulator not in (p.first, p.second) or "T" in r
    ]
    return sec.select(rows).compressed(drop_static=True)


__all__ = ("Parse", "ParsedFragment", "parse", "sample_chain")
