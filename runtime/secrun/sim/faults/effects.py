"""What a fault that moves objects does to the chain's relations, so that the generated suite predicts the
diagnosis the physics will give, not the one the cell was chosen for.

``displace`` and ``unreachable`` shift an object's stack (:func:`~secrun.sim.faults.stacks.stack`) on the
table. A nominal run records, at each moment such a fault can set in (a state's entry, a primitive's
start), what touches what and which objects move with each (:class:`SceneFacts`); :func:`moved_rows`
reads off the rows that the shift changes (what a moved object touched and no longer does, a moved base
that now stands on the table), and :func:`diagnosis` the failure those changes are seen as in the chain:
in S1 at its start, before the precondition is checked, a ``precondition`` failure; later, a
``constant_violation`` or an ``unexpected_change`` in that state. No change the chain watches: None, the
move's own consequence is the diagnosis (the approach misses, the target cannot be planned).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

from secrun.fsm import FailureKind, Machine
from secrun.sim.faults import stacks
from secrun.spec import PAIRS, RelationType, RelationValue, Role

if TYPE_CHECKING:
    from secrun.sim.world import MujocoWorld

N, T = RelationValue.N, RelationValue.T


@dataclass(frozen=True)
class SceneFacts:
    """The scene at one moment of a run, as the moving faults read it.

    Attributes:
        touching: the role pairs in contact (each a frozenset of two role names).
        stacks: for each movable role, the roles that move with it (its stack, lowest first).
    """

    touching: frozenset[frozenset[str]]
    stacks: dict[str, tuple[str, ...]]


def sense_facts(world: MujocoWorld) -> SceneFacts:
    """The scene facts of ``world`` now, from its contact sensors and poses."""
    roles = [r for r in Role if r in world.built.objects]
    objects = world.built.objects
    touching = frozenset(
        frozenset((a.value, b.value))
        for i, a in enumerate(roles)
        for b in roles[i + 1 :]
        if objects[a].geoms and objects[b].geoms and stacks.touching(world, objects[a], objects[b])
    )
    moving: dict[str, tuple[str, ...]] = {}
    for obj in stacks.movable_objects(world):
        group = stacks.stack(world, obj)
        liquids = [c for member in group for c in stacks.contents(world, member)]
        moving[obj.role.value] = tuple(o.role.value for o in (*group, *liquids))
    for liquid in (o for o in objects.values() if o.kind == "content"):
        container = stacks.container_of(world, liquid)
        if container is not None and container.role.value in moving:
            moving[liquid.role.value] = moving[container.role.value]
    return SceneFacts(touching, moving)


def moved_rows(facts: SceneFacts, role: str) -> dict[int, RelationValue]:
    """The rows a shift of ``role``'s stack on the table changes, and what each then reads.

    The stack's members keep their relations among themselves; one that touched the tool or an object left
    behind no longer does; the lowest ends on the table (it stayed on it, or it leaves what it stood in).
    A liquid moves with its container (its stack is the container's).
    """
    moved = facts.stacks.get(role, (role,))
    out: dict[int, RelationValue] = {}
    for row, (a, b) in enumerate(PAIRS):
        pair = (a.value, b.value)
        inside = [r for r in pair if r in moved]
        if len(inside) != 1:
            continue
        (member,) = inside
        other = pair[1] if member == pair[0] else pair[0]
        was = T if frozenset(pair) in facts.touching else N
        now = T if other == Role.PLACE.value and member == moved[0] else N
        if other == Role.PLACE.value and member != moved[0]:
            now = was  # it rests on the moved base, as before
        if now is not was:
            out[row] = now
    return out


@dataclass(frozen=True)
class Diagnosis:
    """A predicted failure: its kind and the rows it may name (the first one is the one predicted)."""

    kind: FailureKind
    rows: tuple[int, ...]


def diagnosis(
    machine: Machine, state: int, changed: dict[int, RelationValue], at_start: bool
) -> Diagnosis | None:
    """The failure the chain reports for rows ``changed`` in ``state`` (None: it watches none of them).

    Args:
        machine: the action's machine. state: the 0-based state the change happens in.
        changed: the rows changed and their new values. at_start: the change happens as S1 is entered,
            before its precondition is checked.
    """
    watched = {r: v for r, v in changed.items() if machine.mask[r]}
    columns = machine.columns
    if at_start and state == 0:
        rows = tuple(r for r, v in sorted(watched.items()) if v is not columns[0][r])
        return Diagnosis(FailureKind.PRECONDITION, rows) if rows else None
    nxt = min(state + 1, machine.last)
    constant = tuple(
        r
        for r, v in sorted(watched.items())
        if machine.types[r] is RelationType.CONSTANT and v is not columns[state][r]
    )
    if constant:
        return Diagnosis(FailureKind.CONSTANT_VIOLATION, constant)
    unexpected = tuple(
        r
        for r, v in sorted(watched.items())
        if machine.types[r] is not RelationType.CONSTANT and v not in (columns[state][r], columns[nxt][r])
    )
    return Diagnosis(FailureKind.UNEXPECTED_CHANGE, unexpected) if unexpected else None


__all__ = ("Diagnosis", "SceneFacts", "diagnosis", "moved_rows", "sense_facts")
