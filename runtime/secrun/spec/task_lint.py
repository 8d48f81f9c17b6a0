"""Task lint: can each step run, and can it follow the steps before it?

Each step's action must exist and load; its binding must name the task's objects, one per role the action
uses, each with the capabilities its role asks for (:func:`secrun.spec.binding.check_binding` on the scene
the step sees, :func:`secrun.spec.task_scenes.step_scene`), with the goal its moves need. The hand holds a
task's ``held`` tool through every step, so each step's tool is that object, and a held-tool action's tool
is never an object on the table (``tool-not-held``).

Then the chain: the value of every pair of objects is tracked through the task. The scene says where each
object starts (on the table, on what it ``rests_on``, hidden under a cover; the hand touches nothing but the
held tool, which touches nothing else); after a step, each row of its last column that is not ``dont_care``
says the value of the pair of objects its two roles are bound to. A step's first column must hold where the
steps before it leave the scene: each of its rows that is not ``dont_care``, on a pair whose value is known,
must have that value (``chain-mismatch``, located at the step, naming the pair, the value expected and the
step that left it). An object a step moves (one of its rows changes) loses what was known of it with objects
the step does not bind: it may have been moved away from them. An object the last column sees (one of its
pairs not A) is in view, so what said it was hidden (A) is forgotten; the hand's relations to a hidden object
are not known from the scene (touch never reads A, the camera does).
"""

from __future__ import annotations

import os
from dataclasses import dataclass
from pathlib import Path

from secrun.exceptions import SecrunError, SpecError, raise_all
from secrun.paths import ACTIONS
from secrun.spec.action import Action
from secrun.spec.binding import check_binding
from secrun.spec.inside_solid import task_problems
from secrun.spec.internal import internal_errors_located
from secrun.spec.library import file_kind
from secrun.spec.loading import check_action_file
from secrun.spec.scene import ObjectShape
from secrun.spec.source import Document, load_file
from secrun.spec.task import BUILTIN_OBJECTS, HAND, TABLE, Task, check_task, task_of
from secrun.spec.task_scenes import step_scene
from secrun.spec.validate import problems_or_model
from secrun.spec.vocabulary import PAIR_NAMES, PAIRS, Capability, RelationType, RelationValue, Role

#: A pair of object names, in sorted order.
Pair = tuple[str, str]


@dataclass(frozen=True)
class Known:
    """What is known of a pair: its value, and who left it so (``the scene``, ``step 2 (put_on)``)."""

    value: RelationValue
    by: str


def pair(a: str, b: str) -> Pair:
    """The pair of two object names, sorted (``bucket-cup``, as traces name it)."""
    return (a, b) if a <= b else (b, a)


def action_path(name: str, task_path: str | Path) -> Path:
    """The action file a step names: a path (relative to the task file's folder, else as given), or a
    shipped action's name (found in the task library's folder, ``tasks/..``, else in ``actions/``)."""
    folder = Path(task_path).parent
    given = Path(name)
    if given.suffix or len(given.parts) > 1:
        beside = folder / given
        return beside if beside.is_file() else given
    library = Path(os.path.normpath(folder / os.pardir))
    return next(
        (p for p in (library / f"{name}.yaml", ACTIONS / f"{name}.yaml") if p.is_file()),
        ACTIONS / f"{name}.yaml",
    )


def lint_task(doc: Document) -> list[SpecError]:
    """Every problem of a loaded task file, in file order: schema, task checks, each step's binding, the
    chain from step to step."""
    result = problems_or_model(doc, Task)
    if isinstance(result, list):
        return result
    task = result
    task._source = doc
    problems = check_task(task)
    if not problems:
        actions, found = step_actions(task, doc.path)
        problems += found
        if not found:
            problems += check_steps(task, actions)
    located = [p for p in problems if isinstance(p, SpecError)]
    return sorted(located, key=lambda e: (e.line, e.col, e.code))


def check_task_file(path: str | Path) -> Task:
    """Load a task file and lint it: the task, ready to run.

    Raises:
        SpecError: its one error; :class:`secrun.exceptions.SpecErrors` when it has several (every one, in
            file order); ``not-a-task`` for an action or scene file; ``internal-error`` for an exception
            secrun did not mean (a bug), located in the file like the others.
    """
    with internal_errors_located(path):
        doc = load_file(path)
        kind = file_kind(path, doc.data)
        if kind != "task":
            raise doc.error(
                (),
                "not-a-task",
                f"{doc.path} is {'an action' if kind == 'action' else 'a scene'} file, not a task (a file in "
                "tasks/, or one with steps:)"
                + (f": run it with `secrun {doc.path} --scene`" if kind == "action" else ""),
            )
        raise_all([f for f in lint_task(doc) if not f.is_warning])
        return task_of(doc)


def step_actions(task: Task, task_path: str | Path) -> tuple[list[Action], list[SecrunError]]:
    """The action of each step, loaded and linted; an action that does not exist or has errors is the
    step's ``unknown-action`` or ``bad-action``."""
    actions: list[Action] = []
    problems: list[SecrunError] = []
    for i, step in enumerate(task.steps):
        path = action_path(step.action, task_path)
        at = ("steps", i, "action")
        if not path.is_file():
            known = ", ".join(sorted(p.stem for p in ACTIONS.glob("*.yaml")))
            problems.append(
                task.error(
                    at,
                    "unknown-action",
                    f"steps[{i}].action: no action {step.action!r} ({path}); shipped actions: {known}",
                )
            )
            continue
        try:
            actions.append(check_action_file(path).action)
        except SpecError as err:
            problems.append(
                task.error(
                    at,
                    "bad-action",
                    f"steps[{i}].action: {path} does not load: {err}; run `secrun lint {path}`",
                )
            )
    return actions, problems


def check_steps(task: Task, actions: list[Action]) -> list[SecrunError]:
    """Each step's binding, then whether its first column holds where the previous steps leave the scene,
    and whether a position of it would lie inside a solid where they leave the objects."""
    problems: list[SecrunError] = []
    for i, action in enumerate(actions):
        bind = _check_bind(task, i, action)
        # A binding that names no object, or one twice, would only repeat itself as the scene's problems.
        problems += bind or check_binding(step_scene(task, i, action.name), action)
    if problems:
        return problems
    known = start_values(task)
    for i, (step, action) in enumerate(zip(task.steps, actions, strict=True)):
        problems += _check_first_column(task, i, action, known)
        leave(known, step.roles(), action, f"steps[{i}] ({action.name})")
    return problems + task_problems(task, actions)


def _check_bind(task: Task, i: int, action: Action) -> list[SecrunError]:
    """Names that are objects, each object in one role, and no object for a role the action leaves unused."""
    out: list[SecrunError] = []
    names = task.names()
    seen: dict[str, Role] = {}
    for role, name in task.steps[i].roles().items():
        at = ("steps", i, "bind", role.value)
        if name not in names:
            out.append(
                task.error(
                    at,
                    "unknown-object",
                    f"steps[{i}].bind.{role.value}: no object {name!r}; the "
                    f"task's objects: {', '.join(names)}",
                )
            )
        elif not action.roles.used(role):
            out.append(
                task.error(
                    at,
                    "unused-role",
                    f"steps[{i}].bind.{role.value}: {action.name} leaves "
                    f"{role.value} unused; bind no object to it",
                    key=True,
                )
            )
        elif name in seen:
            out.append(
                task.error(
                    at,
                    "duplicate-binding",
                    f"steps[{i}].bind.{role.value}: {name} already plays "
                    f"{seen[name].value}; one object plays one role",
                )
            )
        seen.setdefault(name, role)
    held, tool = task.held(), task.steps[i].bind.tool
    at = ("steps", i, "bind", "tool") if tool is not None else ("steps", i, "bind")
    if held is not None and tool != held and action.roles.used(Role.TOOL):
        out.append(
            task.error(
                at,
                "tool-not-held",
                f"steps[{i}].bind.tool: the hand holds {held} through the whole task, so every step's tool "
                f"is {held}, not {tool or 'unbound'}",
            )
        )
    elif held is None and tool in task.scene.objects and Capability.HELD_TOOL in action.roles.of(Role.TOOL):
        out.append(
            task.error(
                at,
                "tool-not-held",
                f"steps[{i}].bind.tool: {action.name}'s tool is held from the start, but {tool} stands on "
                f"the table; make it `held: true` (no pose), and bind it as every step's tool",
            )
        )
    return out


def start_values(task: Task) -> dict[Pair, Known]:
    """The pairs the scene file decides: each object on the table or on what it rests on (a cover standing
    over an object: on the table, the object hidden, so all its pairs A), the hand touching nothing but the
    tool it holds, which touches nothing else."""
    objects = task.scene.objects
    out: dict[Pair, Known] = {}
    hidden = {
        o.pose.rests_on
        for o in objects.values()
        if o.shape is ObjectShape.COVER and o.pose is not None and o.pose.rests_on is not None
    }
    solid = [n for n, o in objects.items() if o.shape is not ObjectShape.CONTENT]
    held = task.held()
    for name in [TABLE, *solid]:
        out[pair(HAND, name)] = Known(RelationValue.T if name == held else RelationValue.N, "the scene")
    for name in solid:
        obj = objects[name]
        if name == held:  # between the pads at home, touching nothing else
            free = [o for o in [TABLE, *solid] if o != name]
            out.update({pair(name, o): Known(RelationValue.N, "the scene") for o in free})
            continue
        below = obj.pose.rests_on if obj.pose is not None else None
        if below is None or obj.shape is ObjectShape.COVER:
            out[pair(name, TABLE)] = Known(RelationValue.T, "the scene")
        else:
            out[pair(name, below)] = Known(RelationValue.T, "the scene")
            out[pair(name, TABLE)] = Known(RelationValue.N, "the scene")
    for name in hidden:
        # The hand's relations to it are left unknown: touch and force never read A, the camera does.
        out.pop(pair(HAND, name), None)
        for other in [TABLE, *solid]:
            if other != name:
                out[pair(name, other)] = Known(RelationValue.A, "the scene")
    return out


def _rows(bind: dict[Role, str], action: Action) -> list[tuple[int, Pair]]:
    """The rows of ``action`` that say something (not ``dont_care``), with their pair of object names."""
    return [
        (row, pair(bind[a], bind[b]))
        for row, ((a, b), spec) in enumerate(zip(PAIRS, action.relations.rows(), strict=True))
        if spec.type is not RelationType.DONT_CARE and a in bind and b in bind
    ]


def _check_first_column(task: Task, i: int, action: Action, known: dict[Pair, Known]) -> list[SecrunError]:
    first = action.sec.columns()[0]
    out: list[SecrunError] = []
    for row, names in _rows(task.steps[i].roles(), action):
        was = known.get(names)
        if was is not None and was.value is not first[row]:
            out.append(
                task.error(
                    ("steps", i),
                    "chain-mismatch",
                    f"steps[{i}] ({action.name}): its first column expects {'-'.join(names)} "
                    f"({PAIR_NAMES[row]}) {first[row].value}, but {was.by} leaves it {was.value.value}",
                )
            )
    return out


def leave(known: dict[Pair, Known], bind: dict[Role, str], action: Action, by: str) -> None:
    """Update ``known`` with what ``action``'s last column leaves (in place)."""
    rows = _rows(bind, action)
    columns = action.sec.rows()
    bound = set(bind.values())
    moved = {
        name
        for row, names in rows
        if len(set(columns[row])) > 1
        for name in names
        if name not in BUILTIN_OBJECTS
    }
    # An object the last column sees (a pair of it not A) is in view: what said it was hidden is stale.
    seen = {n for row, names in rows if columns[row][-1] is not RelationValue.A for n in names}
    for names, was in list(known.items()):
        stale = was.value is RelationValue.A and bool(seen & set(names))
        if stale or any(n in moved for n in names) and not set(names) <= bound:
            del known[names]
    for row, names in rows:
        known[names] = Known(columns[row][-1], by)


__all__ = (
    "Known",
    "action_path",
    "check_steps",
    "leave",
    "lint_task",
    "pair",
    "start_values",
    "step_actions",
)
