"""The chain an action file declares: its ``sec:`` rows labelled by their role pairs.

The sec layer reads action files through the spec layer, which sits above it (docs/design.md §2), so the
file is loaded, validated and (by default) linted exactly as ``secrun lint`` does.
"""

from __future__ import annotations

from pathlib import Path

from secrun.sec.chain import Sec
from secrun.sec.pair import Pair
from secrun.spec import PAIR_NAMES, Action, RelationType, load_action


def sec_of_action(action: Action) -> Sec:
    """The action's chain: rows ``tool-obj1`` ... ``obj2-place`` in seed 002's order R1..R6, its
    ``dont_care`` relations marked, named after the action."""
    pairs = tuple(Pair.parse(name) for name in PAIR_NAMES)
    types = action.relations.rows()
    rows = tuple("".join(v.value for v in row) for row in action.sec.rows())
    dont_care = frozenset(
        p for p, spec in zip(pairs, types, strict=True) if spec.type is RelationType.DONT_CARE
    )
    return Sec(pairs, rows, dont_care, action.name)


def load_sec(path: str | Path, *, lint: bool = True) -> Sec:
    """The chain of an action file.

    Raises:
        SpecError: the file does not load, validate or (with ``lint``) lint; every error is located.
    """
    return sec_of_action(load_action(path, lint=lint))


__all__ = ("load_sec", "sec_of_action")
