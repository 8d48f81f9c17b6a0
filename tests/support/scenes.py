"""A scene written in code rather than in a file: the hand and the table, the objects given, settled."""

from __future__ import annotations

from typing import Any

from secrun.paths import ACTIONS
from secrun.sim.scene import BuiltScene, build_scene, settle
from secrun.spec import load_action
from secrun.spec.scene import Scene


def code_scene(objects: dict[str, Any], action: str | None = None, **extra: Any) -> BuiltScene:  # noqa: ANN401
    """The scene of ``objects`` by role (and ``extra`` scene keys, e.g. ``camera``), built for the shipped
    ``action`` (its sensors) or for none (every bound role sensed, by vision), and settled."""
    scene = Scene.model_validate(
        {
            "action": action or "probe",
            "objects": {
                "tool": {"name": "hand", "shape": "hand"},
                "place": {"name": "table", "shape": "table"},
                **objects,
            },
            **extra,
        }
    )
    built = build_scene(scene, load_action(ACTIONS / f"{action}.yaml") if action else None)
    settle(built)
    return built
