"""The spec layer: the models of action, scene and task files, their loading, lint and schemas.

Imports no other secrun layer and nothing of MuJoCo, Pinocchio or mink.
"""

from __future__ import annotations

from secrun.spec.action import Action, Relations, RelationSpec, Roles, Sec, Thresholds, Timing, state_index
from secrun.spec.binding import check_binding
from secrun.spec.lint import lint_action, lint_document, lint_file, lint_text
from secrun.spec.loading import CheckedAction, check_action_file, load_action
from secrun.spec.positions import BUILTIN_POSITIONS, Anchor, Position
from secrun.spec.primitives import (
    PRIMITIVE_NAMES,
    Close,
    Direction,
    Exert,
    Grasp,
    Motion,
    Move,
    Open,
    Primitive,
    Shape,
    Transit,
    Ungrasp,
    primitive_of,
)
from secrun.spec.scene import (
    Camera,
    Objects,
    ObjectShape,
    ObjectSpec,
    Pose,
    Randomize,
    RobotBase,
    Scene,
    Variation,
    load_scene_file,
)
from secrun.spec.scene_checks import check_scene
from secrun.spec.scene_lint import lint_scene, load_scene_for
from secrun.spec.source import Document, load_file, load_text
from secrun.spec.task import Step, Task, load_task_file
from secrun.spec.task_lint import lint_task
from secrun.spec.validate import validate
from secrun.spec.vocabulary import (
    PAIR_NAMES,
    PAIRS,
    Capability,
    Contact,
    RelationType,
    RelationValue,
    Role,
    Sensor,
    pair_label,
)

__all__ = (
    "BUILTIN_POSITIONS",
    "PAIRS",
    "PAIR_NAMES",
    "PRIMITIVE_NAMES",
    "Action",
    "Anchor",
    "Camera",
    "Capability",
    "CheckedAction",
    "Contact",
    "Close",
    "Direction",
    "Document",
    "Exert",
    "Grasp",
    "Motion",
    "Move",
    "ObjectShape",
    "ObjectSpec",
    "Objects",
    "Open",
    "Pose",
    "Position",
    "Primitive",
    "Randomize",
    "RelationSpec",
    "RelationType",
    "RelationValue",
    "Relations",
    "RobotBase",
    "Role",
    "Roles",
    "Scene",
    "Sec",
    "Sensor",
    "Shape",
    "Step",
    "Task",
    "Transit",
    "Thresholds",
    "Timing",
    "Ungrasp",
    "Variation",
    "check_action_file",
    "check_binding",
    "check_scene",
    "lint_action",
    "lint_document",
    "lint_file",
    "lint_scene",
    "lint_task",
    "lint_text",
    "load_action",
    "load_file",
    "load_scene_file",
    "load_scene_for",
    "load_task_file",
    "load_text",
    "pair_label",
    "primitive_of",
    "state_index",
    "validate",
)
