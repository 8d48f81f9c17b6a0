"""Can a scene serve an action, as far as the two files tell without physics?

The scene must serve that action, bind every role the action uses to an object that offers the
capabilities the role asks for, and define what the action's moves are relative to: a move to
``{onto: goal}`` needs the scene's ``goal`` point. Each problem is located in the scene file, and says where
the action needs what is missing. ``secrun lint`` runs these checks on a scene whose action it finds
(:mod:`secrun.spec.scene_lint`); the scene builder runs them before any physics
(:func:`secrun.sim.scene_checks.check_roles`).
"""

from __future__ import annotations

from secrun.exceptions import SecrunError
from secrun.spec.action import Action
from secrun.spec.positions import Anchor
from secrun.spec.scene import OPEN_SHAPES, Scene
from secrun.spec.source import Document
from secrun.spec.targets import MoveTarget, anchor_role, anchors, move_targets
from secrun.spec.vocabulary import PAIR_NAMES, PAIRS, Capability, Contact, Role


def check_binding(scene: Scene, action: Action, action_doc: Document | None = None) -> list[SecrunError]:
    """Every way ``scene`` cannot serve ``action`` that the files alone show, located in the scene file.

    Args:
        scene: the scene (loaded from a file, for located errors).
        action: the action it must serve.
        action_doc: the action's loaded file, so that a message can point to the line that needs what the
            scene lacks (None: the key path only).
    """
    if action.name != scene.action:
        return [
            scene.error(
                ("action",),
                "wrong-action",
                f"action: this scene serves {scene.action!r}, not {action.name!r}",
            )
        ]
    uses = [t for t in move_targets(action) if t.position is not None]
    problems = (
        _check_roles(scene, action, uses, action_doc)
        + _check_goal(scene, action, uses, action_doc)
        + _check_open(scene, action)
    )
    return sorted(problems, key=lambda e: (getattr(e, "line", 0), getattr(e, "col", 0)))


def _check_roles(
    scene: Scene, action: Action, uses: list[MoveTarget], action_doc: Document | None
) -> list[SecrunError]:
    bound = scene.objects.bound()
    out: list[SecrunError] = []
    for role in Role:
        if not action.roles.used(role):
            continue
        obj = bound.get(role)
        needs = action.roles.of(role)
        if obj is None:
            relative = [
                t for t in uses if t.position is not None and role in map(anchor_role, anchors(t.position))
            ]
            moves = (
                f"; {action.name} moves relative to it: to {_uses(relative, action_doc)}" if relative else ""
            )
            out.append(
                scene.error(
                    ("objects",),
                    "unbound-role",
                    f"objects: {action.name} needs {role.value} ({', '.join(c.value for c in needs)}), "
                    f"but the scene binds only {', '.join(r.value for r in bound) or 'nothing'}{moves}",
                    key=True,
                )
            )
            continue
        offers = obj.offers()
        missing = [c.value for c in needs if c not in offers and c is not Capability.OBJECT]
        if missing:
            out.append(
                scene.error(
                    ("objects", role.value),
                    "missing-capability",
                    f"objects.{role.value}: {obj.name} offers "
                    f"{', '.join(c.value for c in offers) or 'nothing'}; {action.name} needs its "
                    f"{role.value} to be {', '.join(missing)}",
                )
            )
    return out


def _check_goal(
    scene: Scene, action: Action, uses: list[MoveTarget], action_doc: Document | None
) -> list[SecrunError]:
    if scene.goal is not None:
        return []
    relative = [t for t in uses if t.position is not None and Anchor.GOAL in anchors(t.position)]
    if not relative:
        return []
    # No key to point at: the finding goes to the top of the file, where `goal:` would be added.
    return [
        scene.error(
            ("goal",),
            "no-goal",
            f"the scene defines no goal, but {action.name} moves to {_uses(relative, action_doc)}, relative "
            "to the goal: add `goal: [x, y]`, the point on the place it means (world x, y [m])",
            key=True,
        )
    ]


def _check_open(scene: Scene, action: Action) -> list[SecrunError]:
    """What an action puts ``inside`` (a relation's third item, a position) must be open: a container or an
    open box (a box or cylinder has no inside to be down in)."""
    needs: dict[Role, str] = {}
    for row, spec in enumerate(action.relations.rows()):
        if spec.contact is Contact.INSIDE:
            needs.setdefault(PAIRS[row][1], f"relations.{PAIR_NAMES[row]} is 'inside'")
    for target in move_targets(action):
        position = target.position
        if position is not None and position.relation == "inside" and position.anchor is not Anchor.GOAL:
            needs.setdefault(Role(position.anchor.value), f"{target.where} moves inside it")
    bound = scene.objects.bound()
    return [
        scene.error(
            ("objects", role.value, "shape"),
            "not-open",
            f"objects.{role.value}.shape: {action.name} puts something inside {role.value} ({why}), but "
            f"{bound[role].name} is a {bound[role].shape.value}: make it a container or an open_box",
        )
        for role, why in needs.items()
        if role in bound and bound[role].shape not in OPEN_SHAPES
    ]


def _uses(targets: list[MoveTarget], action_doc: Document | None) -> str:
    """``above_goal (states.S3[0], pick_place.yaml:24:8) and onto_goal (states.S3[1], ...)``."""
    words = []
    for target in targets:
        where = target.where
        if action_doc is not None:
            mark = action_doc.locate(target.path)
            where += f", {action_doc.path}:{mark.line}:{mark.col}"
        words.append(f"{target.label} ({where})")
    return " and ".join(words) if len(words) <= 2 else ", ".join(words[:-1]) + f" and {words[-1]}"


__all__ = ("check_binding",)
