"""Success means the world got there: where the moves of a run take things, and whether they stay there.

The MuJoCo world keeps one :class:`Placements` per run (the fsm layer's ``Placing`` protocol, through
:class:`secrun.sim.world.MujocoWorld`):

- **At every transition** (:meth:`Placements.judge_change`), a row the chain expects to become T that
  involves the object the running move carries counts only where that object lies within its placement
  tolerance of where the move is putting it, across (:mod:`secrun.sim.primitives.arrival`): a cup that
  slipped and touched the table 22 cm short of the goal did not make the change the state's moves were
  making. While a push that should bring an object to the goal runs, every change counts only with that
  object at the goal. The tool's own contacts are not judged by where they happen: the hand reaching the
  box a little off its approach has still reached it, and what it does next starts from where it is; nor
  is a transition while a hand primitive or an ``exert`` runs: what they touch is found where it is.
- **What was put somewhere is remembered**: the carried object where its expected contact was made
  (in the frame of what it was put on, so a tray carried on with the cup on it keeps the cup in place),
  and an object a push brought to the goal. An object the hand takes up again is forgotten.
- **When the run ends** (:meth:`Placements.judge_end`), each remembered object must still lie within its
  tolerance of where it was put: a cup knocked along the table after the release, or dragged by the
  retreating hand, is away from its placement although no relation changed.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import mujoco
import numpy as np

from secrun.fsm.world import Misplacement
from secrun.sim.objects import SceneObject
from secrun.sim.primitives import MovePrimitive, SimPrimitive
from secrun.sim.primitives.arrival import horizontal_distance, placement_tolerance
from secrun.spec import PAIRS, RelationValue, Role

N, T = RelationValue.N, RelationValue.T


@dataclass
class Placed:
    """An object a move put somewhere.

    Attributes:
        obj: the object. support: what it was put on (its frame keeps the placement), or None for the place.
        local: its centre in the support's frame (the world's, for the place) [m].
        primitive: the move that put it there. state: the state that move ran in.
        row: the relation whose change put it there, or None (a push to the goal).
        where: in words, ``on the bucket``.
    """

    obj: SceneObject
    support: SceneObject | None
    local: np.ndarray
    primitive: str
    state: str
    row: int | None
    where: str


def _in_frame(obj: SceneObject, support: SceneObject | None, data: mujoco.MjData) -> np.ndarray:
    """``obj``'s centre in ``support``'s body frame (the world's for None) [m]."""
    centre = obj.position(data)
    if support is None:
        return centre
    return support.rotation(data).T @ (centre - support.position(data))


def _name(obj: SceneObject | None) -> str:
    return "the " + obj.name.replace("_", " ") if obj is not None else "the place"


class Placements:
    """Where the moves of one run take things, and what they put somewhere.

    Args:
        data: the simulation state.
        objects: the scene's objects by role.
        states: the machine's state names (for the messages).
    """

    def __init__(
        self, data: mujoco.MjData, objects: Mapping[Role, SceneObject], states: Sequence[str]
    ) -> None:
        self.data = data
        self.objects = objects
        self.states = tuple(states)
        self.placed: dict[int, Placed] = {}  # by the object's body id
        self._state = 0
        self._move: MovePrimitive | None = None  # the move of this state that runs, or ran last
        self._running: SimPrimitive | None = None

    # -- what the world tells it ---------------------------------------------------------------------

    def begin(self, state: int | None) -> None:
        """The outputs of ``state`` start (None: holding still)."""
        self._state = state if state is not None else 0
        self._move = None
        self._running = None

    def started(self, primitive: SimPrimitive) -> None:
        """``primitive`` started (its targets resolved)."""
        self._running = primitive
        if isinstance(primitive, MovePrimitive):
            self._move = primitive
            if primitive.carried is not None:
                self.placed.pop(primitive.carried.body, None)  # taken up again: it goes somewhere else now

    def ended(self, primitive: SimPrimitive, finished: bool) -> None:
        """``primitive`` ended: ``finished`` (it ran to its end) or cut short by a transition."""
        self._running = None
        if finished and isinstance(primitive, MovePrimitive) and primitive.pushed is not None:
            obj, _ = primitive.pushed
            if not primitive.shortfall:
                self._remember(obj, None, primitive, None, "at the goal")

    # -- the fsm layer's Placing protocol ---------------------------------------------------------------

    def judge_change(
        self, state: int, changes: Sequence[tuple[int, RelationValue, RelationValue]]
    ) -> Misplacement | None:
        """None when the change out of ``state`` happened where the state's running move (or, between
        outputs, its last one) was putting the object it carries; else where it was and how far away.

        Remembers each object the change put down.
        """
        move = self._judged_move()
        if move is None:
            return None
        destination = move.destination()
        if move.pushed is not None:
            obj, goal = move.pushed
            away = horizontal_distance(obj.position(self.data), goal)
            if away > placement_tolerance(obj):
                return self._away(obj.role.value, move, away, placement_tolerance(obj), "the goal", None)
        moved = move.carried
        if destination is None or moved is None:
            return None
        made = [
            (row, PAIRS[row])
            for row, old, new in changes
            if old is N and new is T and moved.role in PAIRS[row]
        ]
        if not made:
            return None
        row, pair = made[0]
        tolerance = placement_tolerance(moved)
        away = horizontal_distance(moved.position(self.data), destination)
        if away > tolerance:
            where = move.target.what if move.target is not None else ""
            return self._away(moved.role.value, move, away, tolerance, where, row)
        other = pair[1] if pair[0] is moved.role else pair[0]
        support = self.objects.get(other) if other is not Role.PLACE else None
        self._remember(moved, support, move, row, f"on {_name(self.objects.get(other))}")
        return None

    def judge_end(self) -> tuple[Misplacement, ...]:
        """Every remembered object farther than its tolerance from where it was put (in what it was put
        on), nearest placement first."""
        away = []
        for placed in self.placed.values():
            distance = horizontal_distance(_in_frame(placed.obj, placed.support, self.data), placed.local)
            tolerance = placement_tolerance(placed.obj)
            if distance > tolerance:
                away.append(
                    Misplacement(
                        placed.obj.role.value,
                        placed.primitive,
                        distance,
                        tolerance,
                        placed.where,
                        placed.state,
                        placed.row,
                    )
                )
        return tuple(away)

    # -- helpers -----------------------------------------------------------------------------------------

    def _judged_move(self) -> MovePrimitive | None:
        """The move a change is judged against: the running one, or between outputs the state's last."""
        if self._running is None:
            return self._move
        return self._running if isinstance(self._running, MovePrimitive) else None

    def _away(
        self, role: str, move: MovePrimitive, distance: float, tolerance: float, where: str, row: int | None
    ) -> Misplacement:
        return Misplacement(role, move.label, distance, tolerance, where, self.states[self._state], row)

    def _remember(
        self, obj: SceneObject, support: SceneObject | None, move: MovePrimitive, row: int | None, where: str
    ) -> None:
        local = _in_frame(obj, support, self.data)
        self.placed[obj.body] = Placed(obj, support, local, move.label, self.states[self._state], row, where)


__all__ = ("Placed", "Placements")
