"""How well a parse matches the ground truth its chain carries (seed 001 §IV-B's three measures).

- **Manipulator**: the estimated segment stands for the hand.
- **Frame-wise decomposition accuracy**: the chain's time is cut into frames (:data:`FRAME_RATE` per
  second) and each frame given to a fragment and to a ground-truth step. A fragment spans its touch; as in
  the seed the parse partitions the whole time, so the cut between two fragments is half way from one's
  release to the next one's touch (the way home and the next approach show nothing to cut by), the first
  fragment reaching back to the start and the last on to the end. Fragments and steps are paired one to
  one, most shared frames first; the accuracy is the share of frames whose fragment is paired with their
  step.
- **Recognition**: each step against the label of the fragment paired with it (a step left without one is
  ``missed``); the expected label is the model standing for the step's action, or Unknown when none does.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from secrun.sec.long_chain import Step
from secrun.sec.parse import Parse
from secrun.sec.recognise import model_of

#: Frames per second of the frame-wise accuracy (the trace's snapshot rate).
FRAME_RATE = 20
#: The predicted label of a step no fragment was paired with.
MISSED = "missed"


@dataclass(frozen=True)
class StepResult:
    """One ground-truth step and what the parse made of it.

    Attributes:
        step: the step.
        fragment: the index of the fragment paired with it (None: missed).
        expected: the label it should get (its action's model, or Unknown).
        predicted: the label it got (:data:`MISSED` without a fragment).
    """

    step: Step
    fragment: int | None
    expected: str
    predicted: str

    @property
    def correct(self) -> bool:
        return self.expected == self.predicted


@dataclass(frozen=True)
class Evaluation:
    """The measures of one parse.

    Attributes:
        manipulator_found: the estimated manipulator is the hand.
        frame_accuracy: share of frames whose fragment is paired with their step [0, 1].
        steps: per step, what became of it.
    """

    manipulator_found: bool
    frame_accuracy: float
    steps: tuple[StepResult, ...]

    @property
    def recognition_accuracy(self) -> float:
        return float(np.mean([s.correct for s in self.steps])) if self.steps else 0.0


def fragment_bounds(parse: Parse) -> list[tuple[float, float]]:
    """Per fragment, the stretch of time it is given: [from, to) [s] (module docstring)."""
    spans = [(p.fragment.begin, p.fragment.end) for p in parse.fragments]
    if not spans:
        return []
    start, end = parse.raw.times[0], parse.raw.end
    cuts = [(a_end + b_begin) / 2.0 for (_, a_end), (b_begin, _) in zip(spans, spans[1:], strict=False)]
    edges = [start, *cuts, end + 1.0 / FRAME_RATE]
    return list(zip(edges[:-1], edges[1:], strict=True))


def _frames(start: float, end: float) -> np.ndarray:
    return start + np.arange(int(np.floor((end - start) * FRAME_RATE)) + 1) / FRAME_RATE


def _index(frames: np.ndarray, spans: list[tuple[float, float]]) -> np.ndarray:
    owner = np.full(len(frames), -1)
    for k, (a, b) in enumerate(spans):
        owner[(frames >= a) & (frames < b)] = k
    return owner


def evaluate(parse: Parse) -> Evaluation:
    """The parse against its chain's ground truth (``names`` and ``steps``)."""
    chain = parse.raw
    found = chain.names.get(parse.manipulator.segment) in chain.manipulators
    steps = chain.steps
    frames = _frames(chain.times[0], chain.end)
    mine = _index(frames, fragment_bounds(parse))
    truth = _index(frames, [(s.start, s.end if k < len(steps) - 1 else np.inf) for k, s in enumerate(steps)])
    shared = np.zeros((len(parse.fragments), len(steps)), dtype=int)
    both = (mine >= 0) & (truth >= 0)
    np.add.at(shared, (mine[both], truth[both]), 1)
    paired: dict[int, int] = {}  # step -> fragment
    order = np.dstack(np.unravel_index(np.argsort(-shared, axis=None, kind="stable"), shared.shape))[0]
    for f, s in order:
        if shared[f, s] > 0 and s not in paired and f not in paired.values():
            paired[int(s)] = int(f)
    accuracy = sum(shared[f, s] for s, f in paired.items()) / max(len(frames), 1)
    results = []
    for k, step in enumerate(steps):
        f = paired.get(k)
        results.append(
            StepResult(
                step,
                f,
                model_of(step.action, parse.models),
                parse.fragments[f].label if f is not None else MISSED,
            )
        )
    return Evaluation(found, float(accuracy), tuple(results))


__all__ = ("FRAME_RATE", "MISSED", "Evaluation", "StepResult", "evaluate", "fragment_bounds")
