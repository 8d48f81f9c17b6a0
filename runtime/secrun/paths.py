"""The one place that knows where the project's data folders are."""

from __future__ import annotations

import os
from pathlib import Path

#: The project root: runtime/secrun/paths.py -> the folder holding actions/, robots/, schemas/.
#: SECRUN_ROOT overrides it for an installed copy that lives elsewhere.
ROOT = Path(os.environ.get("SECRUN_ROOT", Path(__file__).resolve().parents[2]))
ACTIONS = ROOT / "actions"
SCENES = ACTIONS / "scenes"
TASKS = ACTIONS / "tasks"
ROBOTS = ROOT / "robots"
SCHEMAS = ROOT / "schemas"


def default_scene_path(action_path: str | Path) -> Path:
    """``scenes/<stem>.yaml`` beside the action file: the scene ``--scene`` without a value runs."""
    path = Path(action_path)
    return path.parent / "scenes" / f"{path.stem}.yaml"
