"""The label of a SEC row: the two things whose relation the row records.

A row is labelled by a pair of role names (``tool-obj1``, the rows of an action file), of scene objects
(``cup-table``, a chain observed in a scene) or of segment ids (``7-9``, the vision version of the seeds).
Touching is symmetric, so a pair is unordered: it is kept in one canonical order (roles in seed 002's
order tool, obj1, obj2, place; segment ids by number; other names alphabetically) and ``Pair("obj1",
"tool") == Pair("tool", "obj1")``.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass

from secrun.exceptions import ChainError
from secrun.spec import Role

_ROLE_ORDER = {role.value: i for i, role in enumerate(Role)}


def _order(name: str) -> tuple[int, int, str]:
    if name in _ROLE_ORDER:
        return (0, _ROLE_ORDER[name], name)
    if name.isdigit():
        return (1, int(name), name)
    return (2, 0, name)


@dataclass(frozen=True, order=True, repr=False)
class Pair:
    """Two things whose relation a row records, in canonical order.

    Attributes:
        first: a role name, object name or segment id.
        second: the other one; never the same as ``first``.
    """

    first: str
    second: str

    def __post_init__(self) -> None:
        for name in (self.first, self.second):
            if not isinstance(name, str) or not name or "-" in name or name != name.strip():
                raise ChainError(
                    f"{name!r} cannot name one side of a SEC row: use a role, object name or segment id "
                    "(no '-', no blanks around it)"
                )
        if self.first == self.second:
            raise ChainError(f"a SEC row relates two things, not {self.first!r} with itself")
        if _order(self.second) < _order(self.first):
            first, second = self.second, self.first
            object.__setattr__(self, "first", first)
            object.__setattr__(self, "second", second)

    @classmethod
    def parse(cls, label: str | tuple[str | int, str | int] | Pair) -> Pair:
        """``"tool-obj1"``, ``("cup", "table")``, ``(7, 9)`` or a Pair itself, as a Pair.

        Raises:
            ChainError: a label that does not name two different things.
        """
        if isinstance(label, Pair):
            return label
        if isinstance(label, str):
            parts = label.split("-")
            if len(parts) != 2:
                raise ChainError(
                    f"{label!r} is not a row label: write the two things joined by '-', e.g. 'tool-obj1'"
                )
            return cls(*parts)
        if isinstance(label, tuple) and len(label) == 2:
            return cls(str(label[0]), str(label[1]))
        raise ChainError(f"{label!r} is not a row label: give 'a-b', a pair (a, b) or a Pair")

    def __str__(self) -> str:
        return f"{self.first}-{self.second}"

    def __repr__(self) -> str:
        return f"Pair({self.first!r}, {self.second!r})"

    def renamed(self, names: Mapping[str, str]) -> Pair:
        """The pair with each side renamed by ``names`` (sides not in it keep their name)."""
        return Pair(names.get(self.first, self.first), names.get(self.second, self.second))


def row_index(pairs: Sequence[Pair], label: str | tuple[str | int, str | int] | Pair) -> int:
    """Where ``label``'s row is among ``pairs``.

    Raises:
        ChainError: no such row; the message lists the rows there are.
    """
    pair = Pair.parse(label)
    try:
        return pairs.index(pair)
    except ValueError:
        raise ChainError(
            f"the chain has no row {pair}; its rows: {', '.join(str(p) for p in pairs)}"
        ) from None


__all__ = ("Pair", "row_index")
