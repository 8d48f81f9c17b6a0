"""The chain every executed action shows is most similar to its own action file in the whole library (issue 11
point 6), in both variants: no other file scores higher. Ties are with the files whose chains are the same
as far as the variant can tell (role-aware: push, poke and cut; put_on and put_in; role-free also stir with
those three, take_down with put_on).

Role-aware, the observed chain keeps its rows that never change (``observed_chain(..., roles=True,
drop_static=False)``, what :func:`secrun.sec.files.load_chain` reads): the measure compares what each chain
asserts, constant rows included, so dropping them would leave an action file's constant rows without a
partner (stir, whose two constant rows are most of what it asserts, would then score 33 % against its own
file and 50 % against cut's).
"""

from __future__ import annotations

from pathlib import Path

import pytest

from secrun.cli import main
from secrun.paths import ACTIONS
from secrun.sec import RowMatch, load_sec, similarity_matrix
from secrun.sec.files import load_chain
from tests.support.traces import ShippedTrace

ALL = sorted(p.stem for p in ACTIONS.glob("*.yaml"))
FAST = ("put_on", "stir")
LIBRARY = [load_sec(ACTIONS / f"{name}.yaml") for name in ALL]


@pytest.fixture(scope="module")
def traces(shipped_trace: ShippedTrace) -> dict[str, Path]:
    return {name: shipped_trace(name) for name in FAST}


def _assert_most_similar_to_its_own_file(name: str, trace: Path) -> None:
    for rows in RowMatch:
        scores = similarity_matrix([load_chain(trace, rows=rows)], LIBRARY, rows=rows)[0]
        own = scores[ALL.index(name)]
        higher = {other: round(s, 1) for other, s in zip(ALL, scores, strict=True) if s > own + 1e-9}
        assert higher == {}, f"{name} ({rows.value}): {own:.1f} % against its own file, more against {higher}"


@pytest.mark.parametrize("name", FAST)
def test_the_observed_chain_is_most_similar_to_its_own_file(name: str, traces: dict[str, Path]) -> None:
    _assert_most_similar_to_its_own_file(name, traces[name])


@pytest.mark.slow
@pytest.mark.parametrize("name", ALL)
def test_every_executed_action_is_most_similar_to_its_own_file(
    name: str, shipped_trace: ShippedTrace
) -> None:
    _assert_most_similar_to_its_own_file(name, shipped_trace(name, 1))


def test_stir_observed_is_its_file_and_no_other(traces: dict[str, Path]) -> None:
    scores = similarity_matrix([load_chain(traces["stir"])], LIBRARY, rows=RowMatch.LABELS)[0]
    assert scores[ALL.index("stir")] == pytest.approx(100)
    assert max(s for other, s in zip(ALL, scores, strict=True) if other != "stir") < 65


def test_secrun_compare_takes_a_trace(traces: dict[str, Path], capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["compare", str(traces["put_on"]), str(ACTIONS / "put_on.yaml")]) == 0
    out = capsys.readouterr().out
    assert "put_on (put_on.jsonl) ~ put_on, role-aware: 100.0 %" in out
    assert main(["compare", "--free", str(traces["put_on"]), str(ACTIONS / "take_down.yaml")]) == 0
    out = capsys.readouterr().out
    assert "put_on (put_on.jsonl) ~ take_down, role-free, the paper's: 100.0 %" in out
    assert "cup-table" in out  # role-free, a trace's rows are its scene objects' pairs


def test_secrun_compare_refuses_an_old_trace_with_one_line(
    traces: dict[str, Path], tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    old = tmp_path / "old.jsonl"
    old.write_text("".join(traces["put_on"].read_text().splitlines(keepends=True)[1:]))
    assert main(["compare", str(old), str(ACTIONS / "put_on.yaml")]) == 2
    err = capsys.readouterr().err
    assert len(err.splitlines()) == 1 and "old.jsonl:1:1: old-trace" in err, err
