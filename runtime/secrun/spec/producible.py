"""Lint warnings: changes the chain asks for that the state's primitives are not sure to produce.

The chain says *what* changes; the outputs say *how*. A warning marks a how that can fall short of its what
in the world, though the file is well formed and runs:

- ``no-grasp-for-touch``: a tactile row of the hand becomes T in a state whose outputs hold no ``grasp``.
  Only a grasp is sure to close the pads on an object; a closed hand pushing or poking touches it with the
  outside of its fingers, where the pads feel nothing (push senses that touch by vision, poke by force).
- ``no-retreat``: a state that ends the tool's contact with an object it touches but does not hold (it
  pushed or pressed it) moves home, or to a position not relative to that object, straight from the
  contact: the move can drag the object back along with it. A move to a position relative to the object
  that leaves it (over it, beside it with a gap) first is the retreat.

Each is a :class:`SpecError` with ``severity="warning"``: ``secrun lint`` prints it and exits 0 unless
``--strict``; running the action prints it and goes on.
"""

from __future__ import annotations

from secrun.exceptions import SpecError
from secrun.spec.action import Action
from secrun.spec.positions import Position
from secrun.spec.primitives import Grasp, Open, Ungrasp, primitive_of
from secrun.spec.source import Document, KeyPath
from secrun.spec.targets import MoveTarget, anchor_role, move_targets
from secrun.spec.vocabulary import PAIRS, Capability, RelationType, RelationValue, Role, Sensor, pair_label

T = RelationValue.T
#: The rows of the tool's relations R1..R3, by the role the tool relates to.
TOOL_ROWS = {pair[1]: row for row, pair in enumerate(PAIRS) if pair[0] is Role.TOOL}
#: The objects a tool can push, and so drag back.
OBJECTS = (Role.OBJ1, Role.OBJ2)


def producible_warnings(action: Action, doc: Document) -> list[SpecError]:
    """The warnings of a schema-valid action whose rows all have one value per state."""
    return _touch_without_grasp(action, doc) + _no_retreat(action, doc)


def _warning(doc: Document, path: KeyPath, code: str, message: str, *, key: bool = False) -> SpecError:
    mark = doc.locate(path, key=key)
    return SpecError(doc.path, mark.line, mark.col, code, message, severity="warning")


def _touch_without_grasp(action: Action, doc: Document) -> list[SpecError]:
    if Capability.HELD_TOOL in action.roles.of(Role.TOOL):
        return []  # a held tool's tactile relation is its own contact: no grasp makes it
    rows, specs = action.sec.rows(), action.relations.rows()
    out = []
    for role, row in TOOL_ROWS.items():
        spec = specs[row]
        if spec.sensor is not Sensor.TACTILE or spec.type is RelationType.DONT_CARE:
            continue
        values = rows[row]
        for state in range(1, len(values)):
            outputs = action.outputs(state)
            if values[state - 1] is T or values[state] is not T or not outputs:
                continue
            if any(isinstance(p, Grasp) for p in outputs):
                continue
            labels = ", ".join(p.label for p in outputs)
            out.append(
                _warning(
                    doc,
                    ("states", f"S{state}"),
                    "no-grasp-for-touch",
                    f"states.S{state}: {pair_label(row)} is tactile and becomes T in S{state + 1}, but "
                    f"S{state}'s outputs ({labels}) hold no grasp: only a grasp is sure to close the pads "
                    f"on {role.value}, and a closed hand touches with the outside of its fingers, which the "
                    "pads do not feel; grasp it, or sense the relation by vision (or force)",
                    key=True,
                )
            )
    return out


def _no_retreat(action: Action, doc: Document) -> list[SpecError]:
    columns = action.sec.columns()
    moves: dict[KeyPath, MoveTarget] = {t.path: t for t in move_targets(action)}
    held: set[Role] = set()
    out = []
    for state in range(1, action.n_states):
        now, after = columns[state - 1], columns[state]
        # The objects the tool touches without holding, whose contact this state is to end.
        leaving = {
            r
            for r in OBJECTS
            if action.roles.used(r)
            and Capability.CONTENT not in action.roles.of(r)  # a liquid cannot be dragged
            and r not in held
            and now[TOOL_ROWS[r]] is T
            and after[TOOL_ROWS[r]] is not T
        }
        for i, item in enumerate(action.states.get(f"S{state}", [])):
            primitive = primitive_of(item)
            if isinstance(primitive, Grasp):
                held |= {r for r in OBJECTS if after[TOOL_ROWS[r]] is T}
                leaving -= held
            elif isinstance(primitive, Ungrasp | Open):
                held.clear()
            target = moves.get(("states", f"S{state}", i))
            if target is None or not leaving or not (target.builtin or target.position is not None):
                continue
            relative = {r for r in leaving if target.position is not None and _relative(target.position, r)}
            for role in sorted(leaving - relative, key=lambda r: r.value):
                out.append(_drag_warning(doc, target, state, role))
            leaving = {r for r in relative if target.position is not None and _touches(target.position)}
    return out


def _drag_warning(doc: Document, target: MoveTarget, state: int, role: Role) -> SpecError:
    row = TOOL_ROWS[role]
    return _warning(
        doc,
        target.path,
        "no-retreat",
        f"{target.where}: {target.move.label} leaves {role.value} straight from touching it "
        f"({pair_label(row)} is T in S{state} and not in S{state + 1}), and the tool does not hold it: the "
        f"move can drag {role.value} back; move away from it first, to a position relative to it (over it, "
        "or behind it with a gap)",
    )


def _relative(position: Position, role: Role) -> bool:
    return anchor_role(position.anchor) is role


def _touches(position: Position) -> bool:
    """A position relative to an object that stays in contact with it: on it or in it (no height above,
    no offset), or beside it with no gap; over it, or with a gap or a height, the tool has left it."""
    if position.relation == "over" or position.height > 0 or any(position.offset):
        return False
    return position.relation != "behind" or position.gap == 0


__all__ = ("producible_warnings",)
