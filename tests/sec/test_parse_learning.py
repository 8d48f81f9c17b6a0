"""On-line unsupervised learning of model chains (secrun.sec.learning, seed 001 §III-D), on made-up
executions of every library action in random order."""

from __future__ import annotations

import numpy as np
import pytest

from secrun.paths import ACTIONS
from secrun.sec.chain import Sec
from secrun.sec.chained import action_sample, held_tool_actions
from secrun.sec.files import library_chains
from secrun.sec.learning import INITIAL_TAU, OnlineLearner, learn_models
from secrun.sec.parse import sample_chain
from secrun.sec.recognise import library_models

LIBRARY = library_chains(ACTIONS)
HELD = held_tool_actions(ACTIONS)


def _samples(per_action: int, seed: int) -> list[tuple]:
    rng = np.random.default_rng(seed)
    samples = [
        (sample_chain(action_sample(LIBRARY, action, rng, held=HELD)), action.name)
        for action in LIBRARY
        for _ in range(per_action)
    ]
    return [samples[i] for i in rng.permutation(len(samples))]


def test_the_first_sample_is_the_first_model() -> None:
    learner = OnlineLearner()
    (sample, tag), *_ = _samples(1, 0)
    learnt = learner.learn(sample, tag)
    assert not learnt.assimilated and learnt.similarity is None
    assert learner.tau == INITIAL_TAU and len(learner.learnt) == 1


@pytest.mark.parametrize("seed", [0, 1])
def test_learning_converges_to_one_model_per_action_class(seed: int) -> None:
    learner = learn_models(_samples(6, seed))
    models = learner.models()
    # Every action's samples went into one model, and no model holds two classes a chain can tell apart.
    homes = {}
    for k, model in enumerate(learner.learnt):
        for tag in set(model.tags):
            homes.setdefault(tag, set()).add(k)
    assert all(len(h) == 1 for h in homes.values()), homes
    assert sorted(t for m in models for t in m.members) == sorted(s.name for s in LIBRARY)
    # As role-free as the library's own models: never more classes, and the files' merges kept.
    assert len(models) <= len(library_models(LIBRARY)) + 1
    names = {m.name for m in models}
    assert "put_in/put_on/take_down" in names and "hide" in names and "uncover" in names
    assert 50.0 < learner.tau <= 100.0
    assert learner.home("put_on") == learner.home("take_down") == "put_in/put_on/take_down"
    assert learner.home("never_run") == "Unknown"
    assert learner.history[0] == INITIAL_TAU and len(learner.history) == 6 * len(LIBRARY)


def test_a_sample_unlike_every_model_is_a_new_model() -> None:
    learner = learn_models(_samples(3, 4))
    before = len(learner.learnt)
    odd = Sec.of({"1-2": "NTNTNTNTN", "2-3": "TNTNTNTNT"})
    assert not learner.learn(odd, "odd").assimilated
    assert len(learner.learnt) == before + 1
