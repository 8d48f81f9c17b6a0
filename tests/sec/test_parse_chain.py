"""Unlabelled long chains and the made-up chained tasks they are tested on (secrun.sec.long_chain,
secrun.sec.chained): segment ids only, the ground truth aside, label noise as seed 001 §IV-B."""

from __future__ import annotations

import numpy as np
import pytest

from secrun.exceptions import ChainError
from secrun.paths import ACTIONS
from secrun.sec.chained import TOOL, action_sample, chained_task, held_tool_actions
from secrun.sec.files import library_chains
from secrun.sec.long_chain import HAND, long_chain_of, read_long_chain
from secrun.sec.pair import Pair

LIBRARY = library_chains(ACTIONS)
HELD = held_tool_actions(ACTIONS)
BY_NAME = {s.name: s for s in LIBRARY}


def _samples(rows: dict[str, str]) -> list[tuple[float, dict[Pair, str]]]:
    """One sample per letter of equal-length rows over named pairs, 0.05 s apart."""
    pairs = {Pair.parse(k): v for k, v in rows.items()}
    length = len(next(iter(rows.values())))
    return [(0.05 * j, {p: r[j] for p, r in pairs.items()}) for j in range(length)]


def test_rows_are_segment_ids_and_the_names_are_kept_aside() -> None:
    samples = _samples({"hand-cup": "NNTTTNN", "cup-table": "TTTNNNN", "hand-table": "NNNNNNN"})
    chain = long_chain_of(samples, ["hand", "cup", "table"])
    assert {str(p) for p in chain.sec.pairs} == {"1-2", "1-3", "2-3"}
    assert chain.names == {"1": "hand", "2": "cup", "3": "table"}
    assert chain.sec.row("1-2") == "NTTN"  # compressed: a column where some relation changes
    assert chain.times == pytest.approx((0.0, 0.1, 0.15, 0.25))
    assert chain.end == pytest.approx(0.3)


def test_label_noise_switches_a_segment_to_a_fresh_id_for_a_few_samples() -> None:
    samples = _samples(
        {"hand-cup": "N" * 10 + "T" * 30 + "N" * 10, "cup-table": "T" * 50, "hand-table": "N" * 50}
    )
    clean = long_chain_of(samples, ["hand", "cup", "table"])
    noisy = long_chain_of(samples, ["hand", "cup", "table"], noise=0.1, seed=4)
    fresh = sorted(set(noisy.segments) - set(clean.segments), key=int)
    assert fresh, "a rate of 0.1 over 50 samples switches some segment"
    assert all(noisy.names[s] in ("hand", "cup", "table") for s in fresh)
    for segment in fresh:  # a fresh id shows for at most NOISE_LENGTH samples, absent otherwise
        rows = [
            r for p, r in zip(noisy.sec.pairs, noisy.sec.rows, strict=True) if segment in (p.first, p.second)
        ]
        assert all(r[0] == "A" and r[-1] == "A" for r in rows)
    again = long_chain_of(samples, ["hand", "cup", "table"], noise=0.1, seed=4)
    assert again.sec == noisy.sec and again.times == noisy.times  # seeded


def test_noise_is_a_probability() -> None:
    with pytest.raises(ChainError, match="probability"):
        long_chain_of(_samples({"a-b": "NT"}), ["a", "b"], noise=1.5)


@pytest.mark.parametrize("seed", range(4))
def test_a_chained_task_keeps_its_ground_truth(seed: int) -> None:
    rng = np.random.default_rng(seed)
    task = chained_task(LIBRARY, 6, rng, held=HELD)
    assert len(task.steps) == 6
    assert [s.start for s in task.steps] == sorted(s.start for s in task.steps)
    assert all(a.end == b.start for a, b in zip(task.steps, task.steps[1:], strict=False))
    chain = task.long_chain()
    assert chain.names[chain.segment_of(HAND)] == HAND
    for step in task.steps:  # the hand holds what the step binds as its tool (or the tool it holds)
        tool = step.bindings["tool"]
        assert tool == HAND or (tool.startswith(TOOL) and step.action in HELD)


@pytest.mark.parametrize("name", sorted(BY_NAME))
def test_every_library_action_can_be_chained(name: str) -> None:
    """Every action's watched rows show up in its step (the generator keeps the matrix)."""
    sample = action_sample(LIBRARY, BY_NAME[name], np.random.default_rng(0), held=HELD)
    core = BY_NAME[name].core()
    changing = sorted(r for r in sample.sec.rows if len(set(r)) > 1)
    assert len(changing) >= len(core.rows)


def test_a_real_trace_reads_as_a_long_chain(tmp_path) -> None:
    from secrun.testing import run_action

    trace = tmp_path / "put_on.jsonl"
    run_action(ACTIONS / "put_on.yaml", trace=trace)
    chain = read_long_chain(trace)
    hand, cup = chain.segment_of("hand"), chain.segment_of("cup")
    assert chain.sec.row((hand, cup)) == "NTTTN"
    assert [s.action for s in chain.steps] == ["put_on"]  # a single action's trace: its header
    assert all(p.first.isdigit() and p.second.isdigit() for p in chain.sec.pairs)


@pytest.mark.slow
@pytest.mark.parametrize("name", sorted(BY_NAME))
def test_every_library_action_run_in_its_scene_parses_as_its_model(name: str, tmp_path) -> None:
    from secrun.sec.evaluation import evaluate
    from secrun.sec.parse import parse
    from secrun.sec.recognise import library_models
    from secrun.testing import run_action

    trace = tmp_path / f"{name}.jsonl"
    run_action(ACTIONS / f"{name}.yaml", trace=trace)
    result = evaluate(parse(read_long_chain(trace, noise=0.02, seed=1), library_models(LIBRARY)))
    assert result.manipulator_found or name in HELD  # a held tool acts: the knife is the manipulator
    assert [(s.step.action, s.predicted == s.expected) for s in result.steps] == [(name, True)]


def test_a_tool_the_hand_holds_throughout_counts_as_the_manipulator_and_one_it_lets_go_does_not() -> None:
    """Ground truth of the manipulator: the hand, and what it touches in every sample (a held knife moves
    with the hand as one; its rows are the ones that change, so Algorithm 1 finds the knife)."""
    held = _samples({"hand-knife": "TTTTTT", "knife-carrot": "NNTTNN", "carrot-table": "TTTTTT"})
    assert long_chain_of(held, ["hand", "knife", "carrot", "table"]).manipulators == {HAND, "knife"}
    put_down = _samples({"hand-cup": "NTTTTN", "cup-table": "TTNNTT", "hand-table": "NNNNNN"})
    assert long_chain_of(put_down, ["hand", "cup", "table"]).manipulators == {HAND}
