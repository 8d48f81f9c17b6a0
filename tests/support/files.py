"""Copies of shipped files to edit in a test's own folder."""

from __future__ import annotations

import shutil
from pathlib import Path

from secrun.paths import ACTIONS


def copy_put_on(folder: Path, scene_edit: tuple[str, str] | None = None) -> Path:
    """put_on and its default scene in ``folder``, the scene optionally edited (old, new)."""
    (folder / "scenes").mkdir()
    action = folder / "put_on.yaml"
    shutil.copy(ACTIONS / "put_on.yaml", action)
    scene = (ACTIONS / "scenes" / "put_on.yaml").read_text()
    if scene_edit is not None:
        old, new = scene_edit
        assert old in scene
        scene = scene.replace(old, new, 1)
    (folder / "scenes" / "put_on.yaml").write_text(scene)
    return action
