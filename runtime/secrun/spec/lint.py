"""Semantic lint of an action file, beyond what the schema can say (docs/design.md §3).

Every finding is a located :class:`SpecError`; :func:`lint_action` returns them all, in file order: the
errors, and the warnings of :mod:`secrun.spec.producible` (``severity="warning"``). :func:`lint_file` (and
:func:`lint_text`, of text not read from disk) lints a scene file as a scene and a task file as a task
(:func:`secrun.spec.library.file_kind` tells them apart). The SEC table's own checks are in
:mod:`secrun.spec.sec_checks`.
"""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

from secrun.exceptions import SpecError, SpecErrors
from secrun.spec.action import Action, state_index
from secrun.spec.internal import internal_error
from secrun.spec.library import file_kind
from secrun.spec.positions import BUILTIN_POSITIONS, Anchor
from secrun.spec.primitives import CLOSED_SHAPES, Exert, Move, Shape, primitive_of
from secrun.spec.producible import producible_warnings
from secrun.spec.scene_lint import lint_scene
from secrun.spec.sec_checks import check_columns, check_rows, check_start, row_path
from secrun.spec.source import Document, dotted, load_file, load_text
from secrun.spec.targets import move_targets
from secrun.spec.validate import problems_or_model
from secrun.spec.vocabulary import (
    PAIR_NAMES,
    PAIRS,
    Capability,
    Contact,
    RelationType,
    RelationValue,
    Role,
    Sensor,
)

A = RelationValue.A


def lint_file(path: str | Path) -> list[SpecError]:
    """Every problem in one action or scene file: YAML, schema and semantics, errors and warnings.

    Never raises: an exception secrun did not mean (a bug) becomes the file's one ``internal-error``
    finding, so that a lint of many files still reports every other file's findings.
    """
    return _findings(path, lambda: load_file(path))


def lint_text(text: str | bytes, path: str | Path) -> list[SpecError]:
    """:func:`lint_file` of ``text``, read as if it were the file at ``path`` (which need not exist: its
    name and folder say whether it is a scene, and where its action lies)."""
    return _findings(path, lambda: load_text(text, path))


def _findings(path: str | Path, load: Callable[[], Document]) -> list[SpecError]:
    try:
        doc = load()
        kind = file_kind(path, doc.data)
        if kind == "task":
            # Imported here: the task lint loads actions through the loading module, which imports this one.
            from secrun.spec.task_lint import lint_task

            return lint_task(doc)
        return lint_scene(doc) if kind == "scene" else lint_document(doc)
    except SpecErrors as exc:
        return list(exc.errors)
    except SpecError as exc:
        return [exc]
    except Exception as exc:
        return [internal_error(path, exc)]


def lint_document(doc: Document) -> list[SpecError]:
    """Schema problems, or (when the schema holds) the semantic findings."""
    result = problems_or_model(doc, Action)
    if isinstance(result, list):
        return result
    return lint_action(result, doc)


def lint_action(action: Action, doc: Document) -> list[SpecError]:
    """The semantic findings of a schema-valid action."""
    findings: list[SpecError] = []
    findings += check_rows(action, doc)
    if not findings:
        chain = check_columns(action, doc) + check_start(action, doc)
        findings += chain + _check_states(action, doc)
        if not chain:
            # Whether the outputs can produce the chain is worth asking only of a chain that is right.
            findings += producible_warnings(action, doc)
    findings += _check_roles(action, doc)
    findings += _check_positions(action, doc)
    findings += _check_sensors(action, doc)
    findings += _check_inside(action, doc)
    findings += _check_primitives(action, doc)
    findings += _check_name(action, doc)
    return sorted(findings, key=lambda e: (e.line, e.col, e.code))


def _check_roles(action: Action, doc: Document) -> list[SpecError]:
    out = []
    relations = action.relations.rows()
    rows = action.sec.rows()
    for role in Role:
        if action.roles.used(role):
            continue
        if role is Role.TOOL or role is Role.PLACE:
            out.append(
                doc.error(
                    ("roles", role.value),
                    "role-required",
                    f"roles.{role.value} cannot be unused: every action has a tool and a place",
                )
            )
            continue
        for row, pair in enumerate(PAIRS):
            if role not in pair:
                continue
            if relations[row].type is not RelationType.DONT_CARE:
                out.append(
                    doc.error(
                        ("relations", PAIR_NAMES[row]),
                        "unused-role",
                        f"relations.{PAIR_NAMES[row]} involves the unused role {role.value}; "
                        "it must be dont_care",
                    )
                )
            if any(v is not A for v in rows[row]):
                out.append(
                    doc.error(
                        row_path(row),
                        "unused-role",
                        f"sec.{PAIR_NAMES[row]} involves the unused role {role.value}: an absent "
                        "object's relations are A in every column",
                    )
                )
    for name, position in action.positions.items():
        anchors = [position.anchor] + ([position.toward] if position.toward else [])
        for anchor in anchors:
            if anchor is not Anchor.GOAL and not action.roles.used(Role(anchor.value)):
                out.append(
                    doc.error(
                        ("positions", name),
                        "unused-role",
                        f"positions.{name} is relative to {anchor.value}, which this action leaves unused",
                    )
                )
    return out


def _check_positions(action: Action, doc: Document) -> list[SpecError]:
    return [
        doc.error(
            ("positions", name),
            "builtin-position",
            f"positions.{name}: '{name}' is built in (the robot's home pose) and cannot be redefined; "
            "choose another name",
            key=True,
        )
        for name in action.positions
        if name in BUILTIN_POSITIONS
    ]


def _check_sensors(action: Action, doc: Document) -> list[SpecError]:
    out = []
    for row, spec in enumerate(action.relations.rows()):
        if spec.type is RelationType.DONT_CARE:
            continue
        if spec.sensor in (Sensor.TACTILE, Sensor.FORCE) and PAIRS[row][0] is not Role.TOOL:
            out.append(
                doc.error(
                    ("relations", PAIR_NAMES[row], 1),
                    "sensor-mismatch",
                    f"relations.{PAIR_NAMES[row]}: a {spec.sensor.value} sensor is on the robot "
                    "and can only sense relations of the tool; use vision (or position)",
                )
            )
    return out


def _check_inside(action: Action, doc: Document) -> list[SpecError]:
    """``inside`` (a relation's third item, a position kind) only of a role that is a container, and only
    seen by the camera: touch and force feel contact, not where in a box it is."""
    out = []

    def container(anchor: Anchor) -> bool:
        return anchor is not Anchor.GOAL and Capability.CONTAINER in action.roles.of(Role(anchor.value))

    for row, spec in enumerate(action.relations.rows()):
        if spec.contact is not Contact.INSIDE:
            continue
        name, (first, second) = PAIR_NAMES[row], PAIRS[row]
        if spec.sensor is not Sensor.VISION:
            out.append(
                doc.error(
                    ("relations", name, 1),
                    "inside-sensor",
                    f"relations.{name}: 'inside' needs the vision sensor, not {spec.sensor.value}: only the "
                    "camera tells inside a box from on its rim",
                )
            )
        if not container(Anchor(second.value)):
            out.append(
                doc.error(
                    ("relations", name, 2),
                    "inside-not-container",
                    f"relations.{name}: 'inside' means {first.value} inside {second.value}, but roles."
                    f"{second.value} is not a container; give it the container capability",
                )
            )
    # Named positions once each, where they are defined; inline ones where the move writes them.
    defined = [(("positions", name), f"positions.{name}", p) for name, p in action.positions.items()]
    inline = [(t.path, t.where, t.position) for t in move_targets(action) if t.name is None]
    for path, where, position in defined + inline:
        if position is None or position.relation != "inside" or container(position.anchor):
            continue
        why = (
            "the goal is a point on the place"
            if position.anchor is Anchor.GOAL
            else f"roles.{position.anchor.value} is not a container; give it the container capability"
        )
        out.append(
            doc.error(
                path,
                "inside-not-container",
                f"{where}: 'inside: {position.anchor.value}' is down in a container, but {why}",
            )
        )
    return out


def _check_states(action: Action, doc: Document) -> list[SpecError]:
    out = []
    m = action.n_states
    for key in action.states:
        index = state_index(key)
        if index is None or index > m:
            valid = ", ".join(f"S{i}" for i in range(1, m + 1))
            out.append(
                doc.error(
                    ("states", key),
                    "unknown-state",
                    f"states.{key}: no such state; the SEC has {m} columns: {valid}",
                    key=True,
                )
            )
        elif index == m and action.states[key]:
            out.append(
                doc.error(
                    ("states", key),
                    "last-state-output",
                    f"states.{key} is the final state (the SEC's last column): its output must be "
                    "empty, since the action is done there",
                )
            )
    for index in range(1, m):
        if not action.states.get(f"S{index}"):
            out.append(
                doc.error(
                    ("states",),
                    "missing-output",
                    f"states.S{index} is missing or empty: every state but the last needs "
                    f"primitives that bring the scene from column S{index} to S{index + 1}",
                    key=True,
                )
            )
    for key in action.timing.timeouts:
        index = state_index(key)
        if index is None or index > m:
            out.append(
                doc.error(
                    ("timing", "timeouts", key),
                    "unknown-state",
                    f"timing.timeouts.{key}: no such state (S1..S{m})",
                    key=True,
                )
            )
    return out


def _check_primitives(action: Action, doc: Document) -> list[SpecError]:
    out = []
    defined = set(action.positions) | set(BUILTIN_POSITIONS)
    for key, items in action.states.items():
        for i, item in enumerate(items):
            primitive = primitive_of(item)
            path = ("states", key, i)
            out += [
                doc.error(
                    path,
                    "unused-role",
                    f"{_where(path)}: {primitive.label} is relative to {role}, which is unused",
                )
                for role in primitive.anchors()
                if not action.roles.used(Role(role))
            ]
            if isinstance(primitive, Move):
                out += _check_move(primitive, path, defined, doc, action)
            if isinstance(primitive, Exert) and primitive.motion is not None:
                motion = primitive.motion
                if motion.repetitions > 1 and motion.shape not in CLOSED_SHAPES:
                    out.append(
                        doc.error(
                            path,
                            "repeat-open-shape",
                            f"{_where(path)}: exert motion repeats a {motion.shape.value}, whose "
                            "start and end differ; only closed shapes repeat",
                        )
                    )
                if motion.shape is Shape.DMP and motion.weights is None:
                    out.append(doc.error(path, "missing-weights", f"{_where(path)}: shape dmp needs weights"))
            if isinstance(primitive, Exert) and primitive.direction.value == "toward_goal":
                out.append(
                    doc.error(
                        path,
                        "bad-value",
                        f"{_where(path)}: exert needs a fixed direction (down, up, +x, -x, +y, -y)",
                    )
                )
    return out


def _check_move(move: Move, path: tuple, defined: set[str], doc: Document, action: Action) -> list[SpecError]:
    out = []
    if isinstance(move.to, str) and move.to not in defined:
        valid = ", ".join(sorted(defined))
        out.append(
            doc.error(
                path,
                "unknown-position",
                f"{_where(path)}: position '{move.to}' is not defined; defined: {valid}",
            )
        )
    if move.repetitions > 1 and move.shape not in CLOSED_SHAPES:
        out.append(
            doc.error(
                path,
                "repeat-open-shape",
                f"{_where(path)}: repetitions {move.repetitions} need a closed shape (circle, saw, "
                "chop, dmp): a line's start and end differ (seed 002: N > 1 only if they coincide)",
            )
        )
    if move.shape is Shape.DMP and move.weights is None:
        out.append(doc.error(path, "missing-weights", f"{_where(path)}: shape dmp needs weights (3 rows)"))
    if move.weights is not None and move.shape is not Shape.DMP:
        out.append(doc.error(path, "bad-value", f"{_where(path)}: weights only apply to shape dmp"))
    if move.weights is not None and len({len(r) for r in move.weights}) != 1:
        out.append(doc.error(path, "bad-length", f"{_where(path)}: the three weight rows differ in length"))
    return out


def _check_name(action: Action, doc: Document) -> list[SpecError]:
    stem = Path(doc.path).stem
    if doc.path.endswith((".yaml", ".yml")) and stem != action.name:
        return [
            doc.error(
                ("name",),
                "name-mismatch",
                f"name {action.name!r} differs from the file name {stem!r}; they must agree so "
                "`secrun run NAME` and the default scene find it",
            )
        ]
    return []


def _where(path: tuple) -> str:
    return dotted(path)
