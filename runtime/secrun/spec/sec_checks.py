"""The SEC table's own checks: every row as long as the others, constant rows that stay constant and
variable ones that change, no column the machine could not tell from the one before, and a first column the
robot can start from (docs/design.md §3).
"""

from __future__ import annotations

from secrun.exceptions import SpecError
from secrun.spec.action import Action
from secrun.spec.source import Document
from secrun.spec.vocabulary import PAIR_NAMES, PAIRS, RelationType, RelationValue, Role, pair_label

N, T = RelationValue.N, RelationValue.T


def row_path(row: int) -> tuple[str, str]:
    """The key path of the SEC's ``row`` (``('sec', 'tool-obj1')``)."""
    return ("sec", PAIR_NAMES[row])


def check_rows(action: Action, doc: Document) -> list[SpecError]:
    """Every row has as many columns as most rows do, and there are at least two."""
    rows = action.sec.rows()
    lengths = [len(r) for r in rows]
    m = max(set(lengths), key=lengths.count)
    out = []
    for row, length in enumerate(lengths):
        if length != m:
            out.append(
                doc.error(
                    row_path(row),
                    "row-length",
                    f"sec.{PAIR_NAMES[row]} has {length} columns; the other rows have {m}: "
                    "every row needs one value per state",
                )
            )
    if m < 2:
        out.append(
            doc.error(
                ("sec",),
                "too-few-columns",
                f"the SEC has {m} column; an action needs at least 2 (a start and an end)",
                key=True,
            )
        )
    return out


def check_columns(action: Action, doc: Document) -> list[SpecError]:
    """Each row changes as its relation's type says, and each column differs from the one before."""
    rows = action.sec.rows()
    types = [spec.type for spec in action.relations.rows()]
    out = []
    for row, (values, kind) in enumerate(zip(rows, types, strict=True)):
        if kind is RelationType.CONSTANT and len(set(values)) > 1:
            col = next(c for c in range(1, len(values)) if values[c] != values[0])
            out.append(
                doc.error(
                    row_path(row),
                    "constant-changes",
                    f"sec.{PAIR_NAMES[row]} is constant but changes from {values[0].value} to "
                    f"{values[col].value} at S{col + 1}; make it variable or keep it "
                    f"{values[0].value}",
                )
            )
        if kind is RelationType.VARIABLE and len(set(values)) == 1:
            out.append(
                doc.error(
                    ("relations", PAIR_NAMES[row]),
                    "variable-never-changes",
                    f"relations.{PAIR_NAMES[row]} is variable but its row stays "
                    f"{values[0].value}; make it constant (or dont_care)",
                )
            )
    watched = [r for r, kind in enumerate(types) if kind is not RelationType.DONT_CARE]
    columns = action.sec.columns()
    for c in range(1, len(columns)):
        if all(columns[c][r] == columns[c - 1][r] for r in watched):
            out.append(
                doc.error(
                    ("sec",),
                    "no-change",
                    f"column S{c + 1} equals S{c} on every watched (non-dont_care) row: the machine "
                    "could never tell the two states apart; merge them or add the relation "
                    "that changes",
                    key=True,
                )
            )
    return out


def check_start(action: Action, doc: Document) -> list[SpecError]:
    """The first column must be a scene the robot can start from."""
    first = action.sec.columns()[0]
    out = []
    for row in (0, 1, 2):
        if first[row] is T:
            out.append(
                doc.error(
                    row_path(row),
                    "cannot-start",
                    f"{pair_label(row)} is T in S1, but the hand starts free at home: the "
                    "first column must have the tool touching nothing",
                )
            )
    for role in (Role.OBJ1, Role.OBJ2):
        if not action.roles.used(role):
            continue
        rows = [r for r, pair in enumerate(PAIRS) if role in pair and Role.TOOL not in pair]
        if all(first[r] is N for r in rows):
            out.append(
                doc.error(
                    row_path(rows[-1]),
                    "cannot-start",
                    f"in S1 {role.value} touches neither the place nor the other object "
                    f"({', '.join(pair_label(r) for r in rows)} are N): it would float; "
                    "an object must rest on something (T) or be hidden (A)",
                )
            )
    return out
