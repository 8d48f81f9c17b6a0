"""The semantic event chain: which pairs of things touch, at each key moment of an action.

A :class:`Sec` is a small matrix: one row per pair of things (:class:`~secrun.sec.pair.Pair`), one column
per key frame, each cell a relation value N (not touching), T (touching) or A (absent) — the alphabet of
seed 000 eq. (2); seed 000's *extended* SEC adds no values, only descriptors at the transitions, which hang
off the events of :meth:`Sec.derivative`. Rows may be marked ``dont_care`` (an action file's relation
type): they are kept, so the chain reads as a picture of the action, but :meth:`Sec.watched` drops them.

Its forms (docs/sec.md):

- :meth:`Sec.derivative` — the transitions between consecutive columns and the events among them;
  ``sec.derivative().integral() == sec``.
- :meth:`Sec.compressed` — consecutive equal columns merged (and, when asked, rows that never change
  dropped); compressing twice changes nothing more.

Two chains are equal when they give every label the same row (and the same dont_care marks): the order in
which rows are listed does not matter, the labels do. :meth:`Sec.is_permutation_of` ignores the labels.
"""

from __future__ import annotations

from collections import Counter
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from functools import cached_property
from typing import TYPE_CHECKING

import numpy as np

from secrun.exceptions import ChainError
from secrun.sec.pair import Pair, row_index
from secrun.spec import RelationValue

if TYPE_CHECKING:
    from secrun.sec.derivative import Derivative

#: The relation values, in the order of their integer codes (N=0, T=1, A=2).
VALUES = "".join(v.value for v in RelationValue)
_CODE = np.full(256, -1, dtype=np.int8)
_CODE[np.frombuffer(VALUES.encode(), dtype=np.uint8)] = np.arange(len(VALUES), dtype=np.int8)

Label = str | tuple[str | int, str | int] | Pair


def _row(text: str, label: Pair) -> str:
    """``"N T T T N"`` or ``"NTTTN"`` as ``"NTTTN"``."""
    row = "".join(str(text).split())
    bad = sorted(set(row) - set(VALUES))
    if bad or not row:
        raise ChainError(
            f"row {label}: {text!r} is not a SEC row: write N, T or A per column"
            + (f" (not {', '.join(repr(b) for b in bad)})" if bad else "")
        )
    return row


def _letter(value: RelationValue | str) -> str:
    try:
        return RelationValue(value).value
    except ValueError:
        raise ChainError(f"{value!r} is not a relation value: write N, T or A") from None


@dataclass(frozen=True, eq=False)
class Sec:
    """A semantic event chain. Build it with :meth:`of`, :meth:`from_columns`, :func:`secrun.sec.observe`
    or :func:`secrun.sec.sec_of_action`.

    Attributes:
        pairs: the row labels, in the order the rows are shown (labels given as ``"tool-obj1"`` or as
            tuples are kept as Pairs).
        rows: one string per row, a letter N, T or A per column (``"NTTTN"``).
        dont_care: the rows that do not matter to the action (an action file's ``dont_care`` relations).
        name: what the chain is of (an action's name), for tables; not part of equality.
    """

    pairs: tuple[Pair, ...]
    rows: tuple[str, ...]
    dont_care: frozenset[Pair] = frozenset()
    name: str = field(default="", compare=False)

    def __post_init__(self) -> None:
        object.__setattr__(self, "pairs", tuple(Pair.parse(p) for p in self.pairs))
        object.__setattr__(self, "dont_care", frozenset(Pair.parse(p) for p in self.dont_care))
        if len(self.pairs) != len(self.rows):
            raise ChainError(
                f"a SEC needs one row per label: {len(self.pairs)} labels, {len(self.rows)} rows"
            )
        twice = [str(p) for p, n in Counter(self.pairs).items() if n > 1]
        if twice:
            raise ChainError(f"row label {', '.join(twice)} is given twice; each pair of things has one row")
        rows = tuple(_row(r, p) for p, r in zip(self.pairs, self.rows, strict=True))
        lengths = {len(r) for r in rows}
        if len(lengths) > 1:
            shown = ", ".join(f"{p} has {len(r)}" for p, r in zip(self.pairs, rows, strict=True))
            raise ChainError(f"the rows of a SEC have one value per column, but {shown}")
        unknown = sorted(str(p) for p in self.dont_care - set(self.pairs))
        if unknown:
            raise ChainError(f"dont_care row {', '.join(unknown)} is not a row of the chain")
        object.__setattr__(self, "rows", rows)

    # -- building -----------------------------------------------------------------------------------------

    @classmethod
    def of(cls, rows: Mapping[Label, str], *, dont_care: Iterable[Label] = (), name: str = "") -> Sec:
        """A chain from its rows by label: ``Sec.of({"tool-obj1": "N T T T N", ...})``.

        Raises:
            ChainError: a bad label, value or row length.
        """
        return cls(tuple(rows), tuple(rows.values()), frozenset(dont_care), name)

    @classmethod
    def from_columns(
        cls,
        pairs: Sequence[Label],
        columns: Iterable[Sequence[RelationValue | str]],
        *,
        dont_care: Iterable[Label] = (),
        name: str = "",
    ) -> Sec:
        """A chain from its columns, each one value per label in ``pairs`` order.

        Raises:
            ChainError: a column of another length than ``pairs``, a bad label or value.
        """
        labels = tuple(Pair.parse(p) for p in pairs)
        cols = [tuple(_letter(v) for v in c) for c in columns]
        short = [j for j, c in enumerate(cols) if len(c) != len(labels)]
        if short:
            raise ChainError(f"column {short[0] + 1} has {len(cols[short[0]])} values, not one per label")
        if not cols:
            raise ChainError("a SEC needs at least one column")
        rows = tuple("".join(c[i] for c in cols) for i in range(len(labels)))
        return cls(labels, rows, frozenset(dont_care), name)

    # -- reading ------------------------------------------------------------------------------------------

    @property
    def n_columns(self) -> int:
        """The number of columns (key frames; for an action file, its states)."""
        return len(self.rows[0]) if self.rows else 0

    @property
    def columns(self) -> tuple[str, ...]:
        """The columns, each a string of one letter per row in row order."""
        return tuple("".join(c) for c in zip(*self.rows, strict=True))

    def row(self, label: Label) -> str:
        """The row of ``label`` (``"tool-obj1"``, a tuple or a Pair).

        Raises:
            ChainError: no such row; the message lists the rows there are.
        """
        return self.rows[row_index(self.pairs, label)]

    def value(self, label: Label, column: int) -> RelationValue:
        """The relation of ``label`` in ``column`` (0-based: column 0 is state S1)."""
        return RelationValue(self.row(label)[column])

    @property
    def static(self) -> frozenset[Pair]:
        """The rows whose value never changes."""
        return frozenset(p for p, r in zip(self.pairs, self.rows, strict=True) if len(set(r)) == 1)

    @cached_property
    def codes(self) -> np.ndarray:
        """The cells as integers (N=0, T=1, A=2), rows x columns, read-only."""
        raw = np.frombuffer("".join(self.rows).encode(), dtype=np.uint8)
        codes = _CODE[raw].reshape(len(self.rows), self.n_columns)
        codes.flags.writeable = False
        return codes

    # -- forms --------------------------------------------------------------------------------------------

    def select(self, labels: Iterable[Label]) -> Sec:
        """Only the rows of ``labels``, in chain order."""
        keep = {Pair.parse(p) for p in labels}
        return self._with_rows([i for i, p in enumerate(self.pairs) if p in keep])

    def watched(self) -> Sec:
        """The chain without its dont_care rows: what an action asks for."""
        return self._with_rows([i for i, p in enumerate(self.pairs) if p not in self.dont_care])

    def compressed(self, *, drop_static: bool = False) -> Sec:
        """Consecutive equal columns merged into one; with ``drop_static``, rows that never change dropped
        (before merging, so a column that differed only on a static row merges too).

        The result never has two equal consecutive columns, and ``c.compressed() == c`` for it.
        """
        sec = (
            self._with_rows([i for i, p in enumerate(self.pairs) if p not in self.static])
            if drop_static
            else self
        )
        keep = self.kept_columns(drop_static=drop_static)
        return Sec(sec.pairs, tuple("".join(r[j] for j in keep) for r in sec.rows), sec.dont_care, self.name)

    def kept_columns(self, *, drop_static: bool = False) -> tuple[int, ...]:
        """The columns :meth:`compressed` keeps (the first of each run of equal ones), as indices into this
        chain: where each column of the compressed chain began (its state, or its time when observed)."""
        rows = [
            r for p, r in zip(self.pairs, self.rows, strict=True) if not (drop_static and p in self.static)
        ]
        if not rows:
            return (0,) if self.n_columns else ()
        columns = list(zip(*rows, strict=True))
        return (0, *(j for j in range(1, len(columns)) if columns[j] != columns[j - 1]))

    def core(self) -> Sec:
        """What the chain asserts happens: dont_care rows and rows that never change dropped, consecutive
        equal columns merged (``watched().compressed(drop_static=True)``). The similarity compares cores;
        ``watched().kept_columns(drop_static=True)`` says where each of its columns is in this chain."""
        return self.watched().compressed(drop_static=True)

    def asserted(self) -> Sec:
        """What the chain asserts: dont_care rows dropped, consecutive equal columns merged
        (``watched().compressed()``). Unlike :meth:`core` it keeps the rows that never change, a constant
        relation being an assertion too (the content stays in its container); the role-aware similarity
        compares these."""
        return self.watched().compressed()

    def derivative(self) -> Derivative:
        """The first column and the transitions between consecutive columns (seed 000 eq. (3)–(4))."""
        from secrun.sec.derivative import Derivative  # it builds on Sec: imported here, not at the top

        return Derivative.of(self)

    def relabelled(self, names: Mapping[str, str]) -> Sec:
        """The chain with the things in its labels renamed: ``{"cup": "obj1", "hand": "tool"}`` turns an
        observed chain's object pairs into role pairs (names not in ``names`` are kept).

        Raises:
            ChainError: two rows that would get the same label.
        """
        return Sec(
            tuple(p.renamed(names) for p in self.pairs),
            self.rows,
            frozenset(p.renamed(names) for p in self.dont_care),
            self.name,
        )

    def named(self, name: str) -> Sec:
        """The same chain under another name."""
        return Sec(self.pairs, self.rows, self.dont_care, name)

    def _with_rows(self, indices: Sequence[int]) -> Sec:
        pairs = tuple(self.pairs[i] for i in indices)
        return Sec(pairs, tuple(self.rows[i] for i in indices), self.dont_care & set(pairs), self.name)

    # -- comparing ----------------------------------------------------------------------------------------

    def _content(self) -> frozenset[tuple[Pair, str, bool]]:
        return frozenset((p, r, p in self.dont_care) for p, r in zip(self.pairs, self.rows, strict=True))

    def __eq__(self, other: object) -> bool:
        if not isinstance(other, Sec):
            return NotImplemented
        return self._content() == other._content()

    def __hash__(self) -> int:
        return hash(self._content())

    def is_permutation_of(self, other: Sec) -> bool:
        """True when the two chains have the same rows (with the same dont_care marks), whatever their
        labels and order: the same chain, as far as a role-free comparison can tell."""
        mine = Counter((r, p in self.dont_care) for p, r in zip(self.pairs, self.rows, strict=True))
        theirs = Counter((r, p in other.dont_care) for p, r in zip(other.pairs, other.rows, strict=True))
        return mine == theirs

    # -- showing ------------------------------------------------------------------------------------------

    def __str__(self) -> str:
        width = max((len(str(p)) for p in self.pairs), default=0)
        lines = [f"{self.name}:"] if self.name else []
        for p, r in zip(self.pairs, self.rows, strict=True):
            mark = "  (dont_care)" if p in self.dont_care else ""
            lines.append(f"  {str(p):<{width}}  {' '.join(r)}{mark}")
        return "\n".join(lines)


__all__ = ("VALUES", "Label", "Sec")
