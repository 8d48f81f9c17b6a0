"""The similarity of two chains: its defining properties, the orderings the seeds give, and the definition
itself, written out plainly here with loops and checked against the vectorised code on random chains.
"""

from __future__ import annotations

import doctest
import itertools
import random

import numpy as np
import pytest

from secrun import ChainError
from secrun.paths import ACTIONS, ROOT
from secrun.sec import TYPE_SIMILAR, Derivative, Pair, RowMatch, Sec, load_sec, similarity, similarity_matrix
from secrun.sec.generate import random_library
from secrun.sec.spatial import row_match

FILES = sorted(ACTIONS.glob("*.yaml"))
LIBRARY = {p.stem: load_sec(p) for p in FILES}
RANDOM = random_library(60, seed=7)
MATCHES = list(RowMatch)


def _like(first: str, second: str, rows: RowMatch = RowMatch.FREE) -> float:
    return similarity(LIBRARY[first], LIBRARY[second], rows=rows).percent


# -- the definition, plainly --------------------------------------------------------------------------------


def _psi(first: tuple[str, ...], second: tuple[str, ...]) -> float:
    """The shorter row slid along the longer, best count of equal entries over the longer length."""
    short, long = sorted((first, second), key=len)
    best = max(sum(s == long[t + u] for u, s in enumerate(short)) for t in range(len(long) - len(short) + 1))
    return best / len(long)


def _aligned(theta: list[list[int]]) -> int:
    """Largest total of theta over order-preserving one-to-one pairings of columns."""
    rows, cols = len(theta), len(theta[0])
    table = [[0] * (cols + 1) for _ in range(rows + 1)]
    for i in range(rows):
        for j in range(cols):
            table[i + 1][j + 1] = max(table[i][j + 1], table[i + 1][j], table[i][j] + theta[i][j])
    return table[rows][cols]


def _reference(first: Sec, second: Sec, rows: RowMatch) -> tuple[float, float]:
    """ζ_s and ζ_t [0, 1] as docs/sec.md defines them, by brute force."""
    form = Sec.core if rows is RowMatch.FREE else Sec.asserted
    a, b = form(first).derivative(), form(second).derivative()
    if not a.pairs or not b.pairs:
        return (float(a.pairs == b.pairs),) * 2
    if len(a.pairs) > len(b.pairs):
        a, b = b, a

    def changes(d: Derivative, p: Pair) -> tuple[str, ...]:
        return d.changes(p) or (d.initial[d.pairs.index(p)] * 2,)  # a static row: its value, "TT"

    psi = {(p, q): _psi(changes(a, p), changes(b, q)) for p in a.pairs for q in b.pairs}
    if rows is RowMatch.LABELS:
        maps = [{p: (p if p in b.pairs else None) for p in a.pairs}]
    else:
        every = [
            dict(zip(a.pairs, chosen, strict=True))
            for chosen in itertools.permutations(b.pairs, len(a.pairs))
        ]
        totals = [sum(psi[p, q] for p, q in m.items()) for m in every]
        maps = [m for m, total in zip(every, totals, strict=True) if total >= max(totals) - 1e-9]
    temporal = []
    for m in maps:
        partners = len(a.pairs) + len(b.pairs) - sum(q is not None for q in m.values())
        spatial = sum(psi[p, q] for p, q in m.items() if q is not None) / partners
        c1, c2 = len(a.transitions[0]), len(b.transitions[0])
        theta = [
            [
                sum(
                    a.transitions[i][x] == b.transitions[b.pairs.index(q)][y]
                    for i, q in enumerate(m.values())
                    if q is not None
                )
                for y in range(c2)
            ]
            for x in range(c1)
        ]
        if min(c1, c2) == 0:  # no transition in one of them: the one columns, if neither has one
            temporal.append(spatial if c1 == c2 else 0.0)
        else:
            temporal.append(_aligned(theta) / (partners * min(c1, c2)))
    return spatial, max(temporal)


PAIRS = [
    (RANDOM[i], RANDOM[j])
    for i, j in random.Random(1).sample(list(itertools.product(range(60), repeat=2)), 150)
]
PAIRS += [(a, b) for a in LIBRARY.values() for b in LIBRARY.values()]
STILL = [  # chains that assert nothing changes, for the role-aware variant's static rows
    Sec.of({"tool-obj1": "TTT", "obj1-place": "NNN"}),
    Sec.of({"tool-obj1": "TT"}),
    Sec.of({"tool-obj1": "NTN", "obj1-place": "NNN"}),
]
PAIRS += [(a, b) for a in STILL for b in [*STILL, LIBRARY["cut"], LIBRARY["put_on"]]]


@pytest.mark.parametrize("rows", MATCHES)
def test_the_code_computes_the_documented_definition(rows: RowMatch) -> None:
    for first, second in PAIRS:
        spatial, temporal = _reference(first, second, rows)
        got = similarity(first, second, rows=rows)
        assert (got.spatial, got.temporal) == pytest.approx((100 * spatial, 100 * temporal)), (first, second)
        assert got.percent == pytest.approx(50 * (spatial + temporal))


@pytest.mark.parametrize("rows", MATCHES)
def test_the_matrix_is_every_pair_compared(rows: RowMatch) -> None:
    chains = RANDOM[:25] + list(LIBRARY.values())
    matrix = similarity_matrix(chains, rows=rows)
    pairwise = np.array([[similarity(a, b, rows=rows).percent for b in chains] for a in chains])
    assert matrix == pytest.approx(pairwise)
    assert similarity_matrix(chains[:7], chains[3:], rows=rows) == pytest.approx(pairwise[:7, 3:])


# -- defining properties ------------------------------------------------------------------------------------


@pytest.mark.parametrize("rows", MATCHES)
@pytest.mark.parametrize(
    "sec", [*LIBRARY.values(), *RANDOM[:20]], ids=[*LIBRARY, *(s.name for s in RANDOM[:20])]
)
def test_a_chain_is_100_percent_like_itself_and_its_row_permutations(sec: Sec, rows: RowMatch) -> None:
    assert similarity(sec, sec, rows=rows).percent == pytest.approx(100)
    order = list(range(len(sec.pairs)))
    random.Random(2).shuffle(order)
    listed_otherwise = Sec(
        tuple(sec.pairs[i] for i in order), tuple(sec.rows[i] for i in order), sec.dont_care
    )
    assert similarity(sec, listed_otherwise, rows=rows).percent == pytest.approx(100)
    marks = frozenset(
        q for p, q in zip(sec.pairs, (sec.pairs[i] for i in order), strict=True) if p in sec.dont_care
    )
    relabelled = Sec(tuple(sec.pairs[i] for i in order), sec.rows, marks)  # the rows under other labels
    assert similarity(sec, relabelled, rows=RowMatch.FREE).percent == pytest.approx(100)


@pytest.mark.parametrize("rows", MATCHES)
def test_the_measure_is_symmetric(rows: RowMatch) -> None:
    chains = RANDOM + list(LIBRARY.values())
    matrix = similarity_matrix(chains, chains, rows=rows)  # every ordered pair computed on its own
    assert matrix == pytest.approx(matrix.T)
    for first, second in PAIRS[:60]:
        there, back = similarity(first, second, rows=rows), similarity(second, first, rows=rows)
        assert (there.percent, there.spatial, there.temporal) == pytest.approx(
            (back.percent, back.spatial, back.temporal)
        )


@pytest.mark.parametrize("rows", MATCHES)
def test_names_and_dont_care_rows_play_no_part(rows: RowMatch) -> None:
    put_on = LIBRARY["put_on"]
    other = Sec(put_on.pairs, ("NTTTN", "NAANN", "TTTTT", "NNNTT", "TTNNN", "TTTTT"), put_on.dont_care, "x")
    assert similarity(put_on, other, rows=rows).percent == pytest.approx(100)


def test_static_rows_play_no_part_role_free_and_their_value_counts_role_aware() -> None:
    put_on = LIBRARY["put_on"]
    # obj2-place (constant): the bucket stays on the table, against: the bucket is never there.
    absent = Sec(put_on.pairs, (*put_on.rows[:5], "AAAAA"), put_on.dont_care)
    assert similarity(put_on, absent).percent == pytest.approx(100)
    role_aware = similarity(put_on, absent, rows=RowMatch.LABELS)
    assert (role_aware.spatial, role_aware.temporal) == pytest.approx((75, 75))  # 3 of 4 rows agree
    # A constant row one chain asserts and the other does not care about is a row without a partner.
    unsure = Sec(put_on.pairs, put_on.rows, put_on.dont_care | {Pair("obj2", "place")})
    assert similarity(put_on, unsure).percent == pytest.approx(100)
    assert similarity(put_on, unsure, rows=RowMatch.LABELS).percent == pytest.approx(75)
    assert dict(similarity(put_on, unsure, rows=RowMatch.LABELS).rows)[Pair("obj2", "place")] is None


def test_a_chain_without_events_is_like_only_another_without() -> None:
    still, stiller = Sec.of({"a-b": "TTT"}), Sec.of({"c-d": "NN"})
    assert similarity(still, stiller).percent == 100
    assert similarity(still, LIBRARY["put_on"]).percent == similarity(LIBRARY["put_on"], still).percent == 0
    assert similarity(LIBRARY["put_on"], still).rows == tuple(
        (p, None) for p in LIBRARY["put_on"].core().pairs
    )


# -- orderings on the library (seed 000: cut~chop 88 %, cut~stir 55 %, τ_E about 65 %) -----------------------


@pytest.mark.parametrize("rows", MATCHES)
def test_cut_and_chop_are_type_similar(rows: RowMatch) -> None:
    assert _like("cut", "chop", rows) > TYPE_SIMILAR


def test_cut_and_stir_are_not_when_rows_carry_roles() -> None:
    # Role-aware, constant rows are assertions: the cucumber stays on the board (cut); the milk stays in the
    # bucket and the bucket on the table (stir). Each is a row the other chain does not care about, so only
    # tool-obj1 of the four asserted rows has a partner: 25 %, below put_on ~ pick_place.
    cut_stir = similarity(LIBRARY["cut"], LIBRARY["stir"], rows=RowMatch.LABELS)
    assert (cut_stir.percent, cut_stir.spatial, cut_stir.temporal) == pytest.approx((25, 25, 25))
    assert cut_stir.percent < _like("put_on", "pick_place", RowMatch.LABELS) < TYPE_SIMILAR


def test_role_free_cut_and_stir_are_one_chain() -> None:
    # The paper's measure drops static rows, and cut and stir declare the same events (tool-obj1 N T N, a
    # held tool dipped in and out): role-free they are one, as push and poke are (docs/sec.md).
    assert _like("cut", "stir") == _like("cut", "push") == _like("push", "poke") == pytest.approx(100)


@pytest.mark.parametrize("rows", MATCHES)
def test_put_on_and_pick_place_lie_between(rows: RowMatch) -> None:
    between = _like("put_on", "pick_place", rows)
    assert 0 < between < TYPE_SIMILAR < _like("cut", "chop", rows)
    assert between > _like("put_on", "chop", rows)


def test_the_orderings_role_aware() -> None:
    # seed 000's ordering cut~chop > τ_E > cut~stir, and put_on ~ pick_place between τ_E and cut ~ stir
    numbers = {
        pair: _like(*pair, RowMatch.LABELS)
        for pair in [("cut", "chop"), ("put_on", "take_down"), ("put_on", "pick_place"), ("cut", "stir")]
    }
    assert list(numbers.values()) == pytest.approx([87.5, 50, 37.5, 25])


def test_put_on_and_take_down_differ_only_when_rows_carry_roles() -> None:
    assert _like("put_on", "take_down", RowMatch.FREE) == pytest.approx(100)
    assert _like("put_on", "take_down", RowMatch.LABELS) < TYPE_SIMILAR
    free = similarity(LIBRARY["put_on"], LIBRARY["take_down"])
    assert {(str(p), str(q)) for p, q in free.rows} == {
        ("tool-obj1", "tool-obj1"),
        ("obj1-obj2", "obj1-place"),
        ("obj1-place", "obj1-obj2"),
    }


def test_pairs_that_are_alike_both_ways_score_100_both_ways() -> None:
    # chains that repeat each other (push and poke), or each other's rows swapped (put_on and take_down)
    for first, second in [("push", "poke"), ("put_on", "take_down"), ("put_on", "put_on")]:
        result = similarity(LIBRARY[first], LIBRARY[second])
        assert (result.spatial, result.temporal) == (100, 100)


# -- row similarity -----------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("first", "second", "psi"),
    [
        (("NT", "TN"), ("NT", "TN"), 1.0),
        (("NT", "TN"), ("NT", "TN", "NT", "TN"), 0.5),
        (("NT",), ("TN", "NT"), 0.5),
        (("NT",), ("TN",), 0.0),
        (("TN", "NT"), ("NT", "TN"), 0.0),  # same length: no sliding
        (("NA", "AT"), ("NT", "NA", "AT", "TN"), 0.5),
    ],
)
def test_row_similarity(first: tuple[str, ...], second: tuple[str, ...], psi: float) -> None:
    assert row_match(first, second) == row_match(second, first) == psi == _psi(first, second)


@pytest.mark.parametrize("row", [(), ("NN",), ("NX",), ("NTT",)])
def test_a_row_of_changes_is_checked(row: tuple[str, ...]) -> None:
    with pytest.raises(ChainError, match="not a compressed row"):
        row_match(row, ("NT",))


def test_the_result_names_rows_and_aligned_columns() -> None:
    result = similarity(LIBRARY["put_on"], LIBRARY["take_down"], rows=RowMatch.LABELS)
    assert all(p == q for p, q in result.rows)
    assert result.columns == ((0, 0), (1, 1), (2, 2), (3, 3))
    assert similarity(LIBRARY["put_on"], LIBRARY["take_down"]).columns == ((0, 0), (1, 1), (2, 2), (3, 3))
    assert isinstance(result.rows[0][0], Pair)


def test_the_examples_in_docs_sec_md(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.chdir(ROOT)  # the examples name files from the repository root
    failed, tried = doctest.testfile(str(ROOT / "docs" / "sec.md"), module_relative=False, report=True)
    assert tried > 10 and failed == 0, f"{failed} of the examples in docs/sec.md do not give what it says"


def test_role_free_matching_of_too_many_rows_says_what_to_do_instead() -> None:
    wide = Sec.of({f"o{i}-o{i + 1}": "NTN" if i % 2 else "TNT" for i in range(9)})
    assert similarity(wide, wide, rows=RowMatch.LABELS).percent == 100
    with pytest.raises(ChainError, match=r"would try 362,880 row correspondences .* RowMatch.LABELS"):
        similarity(wide, wide)
