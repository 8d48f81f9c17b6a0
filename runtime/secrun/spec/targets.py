"""Where an action's moves go: each move of each state with the position it targets.

Named positions are looked up in ``positions:``, inline ones are their own; ``home`` is built in. The scene
binding checks (what a position needs of the scene) and the lint warnings (whether a move leaves an object
it touches) both read the moves this way.
"""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass

from secrun.spec.action import Action, state_index
from secrun.spec.positions import BUILTIN_POSITIONS, Anchor, Position
from secrun.spec.primitives import Move, Primitive, primitive_of
from secrun.spec.source import KeyPath, dotted
from secrun.spec.vocabulary import Role


@dataclass(frozen=True)
class MoveTarget:
    """One move of one state and where it goes.

    Attributes:
        state: the 1-based state whose outputs hold the move. path: its key path (``states.S3[1]``).
        move: the move. name: the position's name, or None for an inline position.
        position: the position, or None for a built-in one (``home``) and for a name that is not defined
            (lint reports it).
    """

    state: int
    path: KeyPath
    move: Move
    name: str | None
    position: Position | None

    @property
    def builtin(self) -> bool:
        """The move goes to a built-in position (``home``): a pose of the robot, relative to no object."""
        return self.name in BUILTIN_POSITIONS

    @property
    def label(self) -> str:
        """The position as a message names it: ``above_goal``, or ``{onto goal}`` for an inline one."""
        if self.name is not None:
            return self.name
        assert self.position is not None
        return "{" + self.position.describe() + "}"

    @property
    def where(self) -> str:
        """``states.S3[1]``."""
        return dotted(self.path)


def outputs(action: Action) -> Iterator[tuple[int, KeyPath, Primitive, MoveTarget | None]]:
    """Every primitive of every state, in the order they run: its state, key path, and for a move where
    it goes."""
    for key in sorted(action.states, key=lambda k: (state_index(k) or 0, k)):
        index = state_index(key)
        if index is None:
            continue
        for i, item in enumerate(action.states[key]):
            primitive = primitive_of(item)
            path: KeyPath = ("states", key, i)
            if not isinstance(primitive, Move):
                yield index, path, primitive, None
                continue
            to = primitive.to
            if isinstance(to, Position):
                yield index, path, primitive, MoveTarget(index, path, primitive, None, to)
            else:
                yield index, path, primitive, MoveTarget(index, path, primitive, to, action.positions.get(to))


def move_targets(action: Action) -> Iterator[MoveTarget]:
    """Every move of every state, in state order, with its position."""
    for _, _, _, target in outputs(action):
        if target is not None:
            yield target


def anchors(position: Position) -> tuple[Anchor, ...]:
    """What a position is relative to: its anchor, and for ``behind`` the anchor it pushes toward."""
    return (position.anchor,) + ((position.toward,) if position.toward is not None else ())


def anchor_role(anchor: Anchor) -> Role | None:
    """The role an anchor names (None for the goal, which is the scene's point, not a role)."""
    return None if anchor is Anchor.GOAL else Role(anchor.value)


__all__ = ("MoveTarget", "anchor_role", "anchors", "move_targets", "outputs")
