"""Seed 001's parser without physics (secrun.sec.manipulator, decompose, streams, otsu, recognise, parse,
evaluation): hand-built matrices and made-up chained tasks from the library's own chains."""

from __future__ import annotations

import numpy as np
import pytest

from secrun.paths import ACTIONS
from secrun.sec.chain import Sec
from secrun.sec.chained import action_sample, chained_task, held_tool_actions
from secrun.sec.decompose import candidate_fragments, decompose, low_pass, merge_fragments
from secrun.sec.evaluation import evaluate
from secrun.sec.files import library_chains
from secrun.sec.long_chain import LongChain, Step
from secrun.sec.manipulator import estimate_manipulator, touch_blocks
from secrun.sec.otsu import high_mean, otsu_threshold
from secrun.sec.parse import parse, sample_chain
from secrun.sec.recognise import (
    MOST_ROWS,
    UNKNOWN,
    comparable,
    library_models,
    model_of,
    recognise,
    recognition_threshold,
)
from secrun.sec.streams import partitions, stream_hypotheses

LIBRARY = library_chains(ACTIONS)
HELD = held_tool_actions(ACTIONS)
MODELS = library_models(LIBRARY)
BY_NAME = {s.name: s for s in LIBRARY}


def _chain(rows: dict[str, str], times: list[float] | None = None) -> LongChain:
    sec = Sec.of(rows)
    t = tuple(times) if times is not None else tuple(float(j) for j in range(sec.n_columns))
    return LongChain(sec, t, t[-1] + 1.0)


# -- manipulator (Algorithm 1) --------------------------------------------------------------------------


def test_touch_blocks_are_algorithm_1s() -> None:
    assert list(touch_blocks("NTTNNTN")) == [(0, 3), (4, 6)]
    assert list(touch_blocks("NTTT")) == []  # a touch that never ends
    assert list(touch_blocks("TTNT")) == []


def test_the_segment_whose_blocks_stretch_widest_is_the_manipulator() -> None:
    # Segment 7 (the hand) touches 2, then 5, then 8; 2 and 5 touch each other once.
    rows = {
        "2-7": "NTTTNNNNN",
        "5-7": "NNNNTTNNN",
        "7-8": "NNNNNNTTN",
        "2-5": "NNTTTTTTT",
        "5-8": "TTTTTTTTT",
    }
    estimate = estimate_manipulator(Sec.of(rows))
    assert estimate.segment == "7"
    assert estimate.probability["7"] == 1.0
    assert estimate.probability["8"] < 1.0


def test_the_hand_is_found_when_it_moves_one_cup_in_every_step() -> None:
    # Hand 1 and cup 2 share every block of their row; the cup also goes off and onto 3 and the table 4.
    # Only the hand hangs free between the steps.
    rows = {
        "1-2": "NTTTNNTTTNNTTTN",
        "2-3": "NNNTTTTNNNNNNNN",
        "2-4": "TTNNNNNNTTTTNTT",
        "3-4": "TTTTTTTTTTTTTTT",
    }
    chain = _chain(rows)
    estimate = estimate_manipulator(chain.sec, chain.durations())
    assert estimate.probability["2"] >= estimate.probability["1"] - 0.05  # Algorithm 1 alone: a tie
    assert estimate.segment == "1" and estimate.free["1"] > estimate.free["2"]


@pytest.mark.parametrize("seed", range(10))
def test_the_hand_is_found_in_noisy_chained_tasks(seed: int) -> None:
    rng = np.random.default_rng(seed)
    chain = chained_task(LIBRARY, int(rng.integers(3, 9)), rng, held=HELD).long_chain(noise=0.03, seed=seed)
    found = estimate_manipulator(chain.sec, chain.durations()).segment
    assert chain.names[found] == "hand"


# -- decomposition ----------------------------------------------------------------------------------------


def test_low_pass_takes_a_short_flicker_back() -> None:
    chain = _chain({"1-2": "NTNTTN", "1-3": "NNNNNN"}, [0.0, 1.0, 1.05, 1.1, 2.0, 3.0])
    assert low_pass(chain, 0.18).sec.row("1-2") == "NTN"


def test_low_pass_gives_a_noisy_start_the_first_value_that_holds() -> None:
    # A segment id switching back and forth at the start: the row's first lasting value is T.
    chain = _chain({"1-2": "TATATN", "1-3": "NNNNNN"}, [0.0, 0.05, 0.1, 0.15, 0.2, 2.0])
    assert low_pass(chain).sec.row("1-2") == "TN"


def test_a_short_absence_is_a_glitch_a_long_one_a_hiding() -> None:
    chain = _chain({"1-2": "NANAN"}, [0.0, 1.0, 1.3, 2.0, 3.0])
    assert low_pass(chain).sec.row("1-2") == "NAN"  # 0.3 s: taken back; 1 s: kept


def test_fragments_a_moment_apart_are_one_manipulation() -> None:
    # A chop's two strokes, 1.5 s apart, are one; two touches 3 s apart are two.
    chop = _chain({"1-2": "NTNTN"}, [0.0, 1.0, 1.5, 3.0, 3.5])
    assert len(decompose(chop, "1")) == 1
    twice = _chain({"1-2": "NTNTN"}, [0.0, 1.0, 1.5, 4.5, 5.0])
    assert len(decompose(twice, "1")) == 2


def test_an_enclosed_fragment_is_merged() -> None:
    # The hand holds 2 from column 1 to 6 and touches 3 briefly inside it (the bucket as it sets a cup down).
    chain = _chain({"1-2": "NTTTTTN", "1-3": "NNNTNNN"})
    found = candidate_fragments(chain, "1")
    assert len(found) == 2
    merged = merge_fragments(found)
    assert len(merged) == 1 and (merged[0].first, merged[0].last) == (0, 6)
    assert set(merged[0].touched) == {"2", "3"}


def test_a_fragment_of_little_real_touch_is_dropped() -> None:
    raw = _chain({"1-2": "NTNTN"}, [0.0, 1.0, 1.1, 2.9, 3.0])  # T for 0.2 s of 2 s
    filtered = _chain({"1-2": "NTN"}, [0.0, 1.0, 3.0])
    assert decompose(filtered, "1", raw, min_confidence=0.5) == []
    assert len(decompose(filtered, "1", raw, min_confidence=0.1)) == 1


@pytest.mark.parametrize("seed", range(10))
def test_fragments_align_with_the_steps(seed: int) -> None:
    rng = np.random.default_rng(100 + seed)
    chain = chained_task(LIBRARY, int(rng.integers(3, 9)), rng, held=HELD).long_chain(noise=0.02, seed=seed)
    result = parse(chain, MODELS)
    assert len(result.fragments) == len(chain.steps)
    for fragment, step in zip(result.fragments, chain.steps, strict=True):
        assert step.start <= fragment.fragment.begin < fragment.fragment.end <= step.end + 1e-9
    assert evaluate(result).frame_accuracy > 0.85


def test_a_chain_without_a_manipulation_parses_to_no_fragment() -> None:
    # The hand never lets go of what it touches: no [N, T, ..., T, N] block, nothing to cut.
    sec = Sec.of({"1-2": "NTT", "2-3": "TTN"})
    step = Step(0, "pick_place", {"obj1": "cup"}, 0.0, 3.0)
    chain = LongChain(sec, (0.0, 1.0, 2.0), 3.0, {"1": "hand", "2": "cup", "3": "table"}, (step,))
    result = parse(chain, MODELS)
    assert result.fragments == ()
    evaluation = evaluate(result)
    assert evaluation.frame_accuracy == 0.0
    assert [s.predicted for s in evaluation.steps] == ["missed"]


# -- primary, secondary, streams --------------------------------------------------------------------------


def test_primary_and_secondary_objects_of_a_put_on() -> None:
    # 1 hand, 2 cup, 3 bucket, 4 table: the cup goes off the table onto the bucket.
    chain = _chain({"1-2": "NTTTN", "2-3": "NNNTT", "2-4": "TTNNN", "3-4": "TTTTT", "1-4": "NNNNN"})
    (fragment,) = decompose(chain, "1")
    hypotheses = stream_hypotheses(chain, fragment, "1")
    # {bucket, table} together or one stream each; the same again with the cup as a tool held by the hand
    assert [len(h) for h in hypotheses] == [1, 2, 1, 2]
    assert {s.held_tool for h in hypotheses[2:] for s in h} == {True}
    assert hypotheses[0][0].primary == "2" and hypotheses[0][0].secondary == ("3", "4")
    result = parse(chain, MODELS)
    assert result.fragments[0].label == model_of("put_on", MODELS)
    assert len(result.fragments[0].streams) == 1


def test_a_held_tool_acts_in_its_stream() -> None:
    # 1 hand pushes 5, then takes up 2 (a knife) and cuts 3 (a cucumber on the table, 4) with it.
    chain = _chain(
        {"1-5": "NTNNNNN", "1-2": "NNNTTTN", "2-3": "NNNNTNN", "3-4": "TTTTTTT", "4-5": "TTTTTTT"},
        [0.0, 1.0, 4.0, 7.0, 8.0, 9.0, 10.0],  # 3 s between letting go of 5 and taking up 2
    )
    result = parse(chain, MODELS)
    assert result.manipulator.segment == "1"
    ((stream, recognition),) = result.fragments[1].streams
    assert stream.held_tool and stream.manipulator == "2"
    assert recognition.label == model_of("cut", MODELS) and recognition.similarity == 100.0


def test_two_secondary_objects_can_be_two_parallel_streams() -> None:
    # Hand 1 pushes 6, takes knife 2 from its rack, which cuts cucumber 3 and then cucumber 4, puts it back
    # and pushes 6 again. One stream of both cucumbers is like no model; two streams, each the knife
    # against one cucumber, are each a cut.
    rows = {
        "1-6": "NTNNNNNNTN",
        "1-2": "NNNTTTTNNN",
        "2-3": "NNNNTNNNNN",
        "2-4": "NNNNNTNNNN",
        "3-5": "TTTTTTTTTT",
        "4-5": "TTTTTTTTTT",
        "5-6": "TTTTTTTTTT",
    }
    chain = _chain(rows, [0.0, 1.0, 2.0, 5.0, 6.0, 7.0, 8.0, 9.0, 12.0, 13.0])
    result = parse(chain, MODELS)
    assert result.manipulator.segment == "1"
    fragment = result.fragments[1]
    assert sorted(s.secondary for s, _ in fragment.streams) == [("3",), ("4",)]
    assert {r.label for _, r in fragment.streams} == {model_of("cut", MODELS)}
    assert all(s.held_tool for s, _ in fragment.streams)


def test_partitions_are_bell_numbers() -> None:
    assert [sum(1 for _ in partitions(list("abcde"[:n]))) for n in range(6)] == [1, 1, 2, 5, 15, 52]


# -- Otsu and recognition ---------------------------------------------------------------------------------


def test_otsu_splits_bimodal_similarities_between_the_modes() -> None:
    rng = np.random.default_rng(0)
    low, high = rng.normal(30, 5, 200).clip(0, 100), rng.normal(90, 3, 100).clip(0, 100)
    threshold = otsu_threshold(np.concatenate([low, high]))
    assert low.max() < threshold < high.min()
    assert high_mean(np.concatenate([low, high])) == pytest.approx(high.mean(), abs=0.5)


def test_otsu_of_two_far_clusters_is_half_way() -> None:
    assert otsu_threshold([10, 12, 11, 90, 91]) == pytest.approx(51.0, abs=1.0)
    assert otsu_threshold([70, 70]) < 70


def test_a_chain_of_many_changing_rows_is_compared_on_its_busiest() -> None:
    rows = {f"1-{k}": "NT" * (k % 3 + 1) + "N" for k in range(2, 13)}
    width = max(len(r) for r in rows.values())
    chain = Sec.of({p: r.ljust(width, "N") for p, r in rows.items()})
    cut = comparable(chain)
    assert len(cut.pairs) == MOST_ROWS
    assert recognise(chain, MODELS, 90.0).similarity < 50.0  # compared, not refused


def test_models_merge_the_actions_a_role_free_chain_cannot_tell_apart() -> None:
    names = {m.name for m in MODELS}
    assert "cut/poke/push/stir" in names and "put_in/put_on/take_down" in names
    assert sum(len(m.members) for m in MODELS) == len(LIBRARY)


@pytest.mark.parametrize("name", sorted(BY_NAME))
def test_every_library_action_is_recognised_when_chained(name: str) -> None:
    rng = np.random.default_rng(7)
    plan = [None, BY_NAME[name]] if name == "uncover" else [BY_NAME[name]]
    task = chained_task(LIBRARY, len(plan) + 2, rng, plan=[*plan, None, None][: len(plan) + 2], held=HELD)
    chain = task.long_chain(noise=0.01, seed=1)
    result = evaluate(parse(chain, MODELS))
    step = next(s for s in result.steps if s.step.action == name)
    assert step.predicted == model_of(name, MODELS)


@pytest.mark.parametrize("missing", ["hide", "pick_place", "chop", "push_to"])
def test_an_action_missing_from_the_library_comes_out_unknown(missing: str) -> None:
    models = library_models([s for s in LIBRARY if s.name != missing])
    rng = np.random.default_rng(11)
    plan = [None, BY_NAME[missing]]
    task = chained_task(LIBRARY, 4, rng, plan=plan, held=HELD)
    result = evaluate(parse(task.long_chain(noise=0.01, seed=2), models))
    assert [s.predicted for s in result.steps if s.step.action == missing] == [UNKNOWN]
    assert result.recognition_accuracy == 1.0  # the known ones around it are still recognised
    again = evaluate(parse(task.long_chain(noise=0.01, seed=2), MODELS))
    assert [s.predicted for s in again.steps if s.step.action == missing] == [model_of(missing, MODELS)]


def test_a_sample_of_a_missing_action_is_no_model() -> None:
    models = library_models([s for s in LIBRARY if s.name != "hide"])
    sample = sample_chain(action_sample(LIBRARY, BY_NAME["hide"], np.random.default_rng(3), held=HELD))
    assert recognise(sample, models, recognition_threshold(models)).label == UNKNOWN
    assert recognise(sample, MODELS, recognition_threshold(MODELS)).label == "hide"
