"""The SEC type: labels, building from action files and from observed samples, equality, and its forms.

Parametrised over the action files on disk and over random valid chains; no physics.
"""

from __future__ import annotations

import random
from pathlib import Path

import numpy as np
import pytest

from secrun import ChainError
from secrun.paths import ACTIONS
from secrun.sec import Event, Pair, Sec, load_sec, observe
from secrun.sec.generate import random_library
from secrun.spec import PAIR_NAMES, RelationType, RelationValue, load_action

FILES = sorted(ACTIONS.glob("*.yaml"))
RANDOM = random_library(40, seed=11)
CHAINS = [load_sec(p) for p in FILES] + RANDOM
IDS = [p.stem for p in FILES] + [s.name for s in RANDOM]

PUT_ON = Sec.of(
    {
        "tool-obj1": "N T T T N",
        "tool-obj2": "N N N N N",
        "tool-place": "N N N N N",
        "obj1-obj2": "N N N T T",
        "obj1-place": "T T N N N",
        "obj2-place": "T T T T T",
    },
    dont_care=["tool-obj2", "tool-place"],
    name="put_on",
)


# -- labels -------------------------------------------------------------------------------------------------


def test_a_pair_is_unordered_and_kept_in_canonical_order() -> None:
    assert (
        Pair("obj1", "tool")
        == Pair("tool", "obj1")
        == Pair.parse("tool-obj1")
        == Pair.parse(("obj1", "tool"))
    )
    assert str(Pair("place", "obj2")) == "obj2-place"
    assert str(Pair.parse((9, 10))) == "9-10"  # segment ids by number
    assert str(Pair("table", "cup")) == "cup-table"


@pytest.mark.parametrize(
    ("label", "message"),
    [
        ("tool", "not a row label"),
        ("a-b-c", "not a row label"),
        ("cup-cup", "not 'cup' with itself"),
        ((" cup", "table"), "cannot name one side"),
        (3, "not a row label"),
    ],
)
def test_a_bad_label_is_a_chain_error(label: object, message: str) -> None:
    with pytest.raises(ChainError, match=message):
        Pair.parse(label)  # type: ignore[arg-type]


# -- building -----------------------------------------------------------------------------------------------


@pytest.mark.parametrize("path", FILES, ids=[p.stem for p in FILES])
def test_an_action_file_gives_its_rows_by_role_pair(path: Path) -> None:
    action = load_action(path)
    sec = load_sec(path)
    assert sec.name == action.name
    assert [str(p) for p in sec.pairs] == list(PAIR_NAMES)
    assert sec.rows == tuple("".join(v.value for v in row) for row in action.sec.rows())
    assert sec.n_columns == action.n_states
    dont_care = {str(p) for p in sec.dont_care}
    assert dont_care == {
        n
        for n, r in zip(PAIR_NAMES, action.relations.rows(), strict=True)
        if r.type is RelationType.DONT_CARE
    }


def test_put_on_as_written_in_code_is_the_file() -> None:
    assert load_sec(ACTIONS / "put_on.yaml") == PUT_ON


@pytest.mark.parametrize(
    ("rows", "message"),
    [
        ({"tool-obj1": "N T", "obj1-place": "T T N"}, r"tool-obj1 has 2, obj1-place has 3"),
        ({"tool-obj1": "N X T"}, r"not a SEC row: write N, T or A per column \(not 'X'\)"),
        ({"tool-obj1": ""}, "not a SEC row"),
        ({"tool-obj1": "N T", "obj1-tool": "N T"}, "tool-obj1 is given twice"),
    ],
)
def test_a_bad_chain_is_a_chain_error(rows: dict[str, str], message: str) -> None:
    with pytest.raises(ChainError, match=message):
        Sec.of(rows)


def test_dont_care_names_rows_of_the_chain() -> None:
    with pytest.raises(ChainError, match="dont_care row obj1-obj2 is not a row of the chain"):
        Sec.of({"tool-obj1": "N T"}, dont_care=["obj1-obj2"])


def test_columns_and_rows_are_the_same_cells() -> None:
    sec = Sec.from_columns(["hand-cup", "cup-table"], [["N", "T"], [RelationValue.T, "T"], ["T", "N"]])
    assert sec.rows == ("NTT", "TTN")
    assert sec.columns == ("NT", "TT", "TN")
    assert sec.value("cup-hand", 2) is RelationValue.T
    assert sec.codes.tolist() == [[0, 1, 1], [1, 1, 0]]
    with pytest.raises(ValueError):
        sec.codes[0, 0] = 2  # read-only: the chain is immutable


def test_a_missing_row_lists_the_rows_there_are() -> None:
    with pytest.raises(ChainError, match="no row obj1-obj2; its rows: cup-hand, cup-table"):
        Sec.of({"hand-cup": "NT", "cup-table": "TN"}).row("obj1-obj2")


# -- equality -----------------------------------------------------------------------------------------------


@pytest.mark.parametrize("sec", CHAINS, ids=IDS)
def test_equality_ignores_the_order_of_rows_but_not_their_labels(sec: Sec) -> None:
    order = list(range(len(sec.pairs)))
    random.Random(0).shuffle(order)
    shuffled = Sec(tuple(sec.pairs[i] for i in order), tuple(sec.rows[i] for i in order), sec.dont_care)
    assert shuffled == sec and hash(shuffled) == hash(sec)
    assert shuffled.is_permutation_of(sec)
    # The same rows under permuted labels (each row keeps its dont_care mark).
    labels = tuple(sec.pairs[i] for i in order)
    marks = frozenset(q for p, q in zip(sec.pairs, labels, strict=True) if p in sec.dont_care)
    relabelled = Sec(labels, sec.rows, marks)
    assert relabelled.is_permutation_of(sec)
    moved = any(sec.row(q) != r for q, r in zip(labels, sec.rows, strict=True))
    assert (relabelled == sec) is (not moved and marks == sec.dont_care)


def test_put_on_and_take_down_are_one_chain_up_to_labels() -> None:
    take_down = load_sec(ACTIONS / "take_down.yaml")
    assert take_down != PUT_ON
    assert take_down.is_permutation_of(PUT_ON)
    assert not load_sec(ACTIONS / "pick_place.yaml").is_permutation_of(PUT_ON)


def test_the_name_and_dont_care_marks() -> None:
    assert PUT_ON.named("other") == PUT_ON
    assert Sec(PUT_ON.pairs, PUT_ON.rows) != PUT_ON  # dont_care marks are part of the chain
    assert len({PUT_ON, PUT_ON.named("other"), load_sec(ACTIONS / "put_on.yaml")}) == 1


def test_relabelling_turns_objects_into_roles() -> None:
    seen = Sec.of({"hand-cup": "NTTTN", "cup-bucket": "NNNTT", "cup-table": "TTNNN", "bucket-table": "TTTTT"})
    roles = seen.relabelled({"hand": "tool", "cup": "obj1", "bucket": "obj2", "table": "place"})
    assert roles == PUT_ON.watched()


# -- forms --------------------------------------------------------------------------------------------------


@pytest.mark.parametrize("sec", CHAINS, ids=IDS)
def test_the_derivative_integrates_back_to_the_chain(sec: Sec) -> None:
    derivative = sec.derivative()
    assert derivative.integral() == sec
    assert all(len(row) == sec.n_columns - 1 for row in derivative.transitions)
    changes = [(e.pair, e.column) for e in derivative.events]
    expected = [
        (p, j)
        for j in range(1, sec.n_columns)
        for p, r in zip(sec.pairs, sec.rows, strict=True)
        if r[j] != r[j - 1]
    ]
    assert changes == expected


def test_the_events_of_put_on() -> None:
    derivative = PUT_ON.derivative()
    assert derivative.initial == "NNNNTT"
    assert derivative.changes("tool-obj1") == ("NT", "TN")
    assert derivative.changes("obj2-place") == ()
    assert [str(e) for e in derivative.events] == [
        "tool-obj1 NT at column 2",
        "obj1-place TN at column 3",
        "obj1-obj2 NT at column 4",
        "tool-obj1 TN at column 5",
    ]
    assert derivative.events[0] == Event(Pair("tool", "obj1"), 1, RelationValue.N, RelationValue.T)


@pytest.mark.parametrize("sec", CHAINS, ids=IDS)
@pytest.mark.parametrize("drop_static", [False, True])
def test_compressing_merges_equal_columns_once_and_for_all(sec: Sec, drop_static: bool) -> None:
    compressed = sec.compressed(drop_static=drop_static)
    assert compressed.compressed(drop_static=drop_static) == compressed
    assert all(a != b for a, b in zip(compressed.columns, compressed.columns[1:], strict=False))
    kept = sec.kept_columns(drop_static=drop_static)
    assert compressed == Sec(
        compressed.pairs,
        tuple("".join(sec.row(p)[j] for j in kept) for p in compressed.pairs),
        compressed.dont_care,
    )
    if drop_static:
        assert not compressed.static
        assert set(compressed.pairs) == set(sec.pairs) - sec.static


@pytest.mark.parametrize("path", FILES, ids=[p.stem for p in FILES])
def test_an_action_file_is_compressed_and_its_core_keeps_the_changing_watched_rows(path: Path) -> None:
    sec = load_sec(path)
    assert sec.compressed() == sec  # lint: every column differs from the one before
    core = sec.core()
    action = load_action(path)
    variable = {
        n for n, r in zip(PAIR_NAMES, action.relations.rows(), strict=True) if r.type is RelationType.VARIABLE
    }
    assert {str(p) for p in core.pairs} == variable
    assert core.n_columns == sec.n_columns  # each column changes a variable row


def test_a_chain_with_repeated_columns_compresses() -> None:
    sec = Sec.of({"a-b": "NNTTTN", "b-c": "TTTTTT", "a-c": "NANNNN"}, dont_care=["a-c"])
    assert sec.compressed().rows == ("NNTN", "TTTT", "NANN")
    assert sec.kept_columns() == (0, 1, 2, 5)
    assert sec.compressed(drop_static=True).rows == ("NNTN", "NANN")
    assert sec.core() == Sec.of({"a-b": "NTN"})
    assert sec.watched().kept_columns(drop_static=True) == (0, 2, 5)


def test_a_chain_that_never_changes_has_an_empty_core() -> None:
    core = Sec.of({"a-b": "TTT", "b-c": "NNN"}).core()
    assert core.pairs == () and core.n_columns == 0


# -- observed chains ----------------------------------------------------------------------------------------


def _samples(sec: Sec, hold: int, dt: float = 0.02) -> list[tuple[float, dict[str, str]]]:
    """Each column of ``sec`` held for ``hold`` samples."""
    return [
        ((j * hold + k) * dt, {str(p): c[i] for i, p in enumerate(sec.pairs)})
        for j, c in enumerate(sec.columns)
        for k in range(hold)
    ]


@pytest.mark.parametrize("sec", CHAINS, ids=IDS)
@pytest.mark.parametrize("debounce", [1, 3])
def test_observing_a_chain_gives_it_back_compressed(sec: Sec, debounce: int) -> None:
    observed = observe(_samples(sec, hold=5), debounce=debounce)
    assert observed.sec == Sec(sec.pairs, sec.rows).compressed()
    assert observed.times == pytest.approx([j * 5 * 0.02 for j in sec.kept_columns()])


def test_flicker_shorter_than_the_debounce_is_not_a_column() -> None:
    samples = [(0.0, {"hand-cup": "N"}), (0.1, {"hand-cup": "T"}), (0.2, {"hand-cup": "N"})]
    samples += [(0.3 + 0.1 * k, {"hand-cup": "T"}) for k in range(3)]
    samples += [(0.6, {"hand-cup": "A"}), (0.7, {"hand-cup": "N"}), (0.8, {"hand-cup": "N"})]
    observed = observe(samples, debounce=2)
    assert observed.sec.rows == ("NTN",)
    assert observed.times == (0.0, 0.3, 0.7)  # when each change began, not when it was confirmed


def test_a_sample_may_name_only_what_changed_and_a_pair_seen_later_was_absent() -> None:
    samples = [
        (0.0, {"hand-cup": "N", "cup-table": "T"}),
        (1.0, {"hand-cup": "T"}),
        (2.0, {"cup-table": "N", "cup-bucket": "N"}),
        (3.0, {"cup-bucket": "T"}),
    ]
    observed = observe(samples, pairs=["bucket-table"], name="seen")
    assert [str(p) for p in observed.sec.pairs] == ["bucket-table", "cup-hand", "cup-table", "bucket-cup"]
    assert observed.sec.rows == ("AAAA", "NTTT", "TTNN", "AANT")
    assert observed.times == (0.0, 1.0, 2.0, 3.0)
    assert observed.sec.name == "seen"


@pytest.mark.parametrize(
    ("samples", "debounce", "message"),
    [
        ([], 1, "no samples"),
        ([(1.0, {"a-b": "N"}), (0.5, {"a-b": "T"})], 1, r"must not go back: t=0.5 s after t=1.0 s"),
        ([(0.0, {"a-b": "touching"})], 1, r"a-b is 'touching'; a relation is one of N, T, A"),
        ([(0.0, {"a-b": "N"})], 0, "at least 1, not 0"),
    ],
)
def test_bad_samples_are_chain_errors(samples: list, debounce: int, message: str) -> None:
    with pytest.raises(ChainError, match=message):
        observe(samples, debounce=debounce)


# -- the random chains of the bench -------------------------------------------------------------------------


@pytest.mark.parametrize("sec", RANDOM, ids=[s.name for s in RANDOM])
def test_random_chains_keep_the_rules_of_an_action_file(sec: Sec) -> None:
    watched = sec.watched()
    assert 3 <= sec.n_columns <= 12
    assert all(a != b for a, b in zip(watched.columns, watched.columns[1:], strict=False))
    assert watched.static != frozenset(watched.pairs)  # at least one variable row


def test_random_chains_are_seeded() -> None:
    assert random_library(5, seed=3) == random_library(5, seed=3)
    assert random_library(5, seed=3) != random_library(5, seed=4)
    assert np.mean([s.n_columns for s in random_library(200)]) == pytest.approx(7.5, abs=0.5)


def test_a_chain_prints_as_the_action_file_writes_it() -> None:
    assert str(PUT_ON).splitlines()[:3] == [
        "put_on:",
        "  tool-obj1   N T T T N",
        "  tool-obj2   N N N N N  (dont_care)",
    ]


def test_a_bad_value_in_a_column_is_a_chain_error() -> None:
    with pytest.raises(ChainError, match="'touching' is not a relation value: write N, T or A"):
        Sec.from_columns(["a-b"], [["N"], ["touching"]])
    assert Sec(("a-b",), ("N T",)) == Sec.of({"b-a": "NT"})  # type: ignore[arg-type]
