"""`secrun lint` reads a scene file as a scene: its model, the scene checks that need no physics, and the
checks against the action beside its folder (roles bound, capabilities, the goal its moves need).

Parametrised over the scenes on disk: every shipped scene lints clean, and every bad scene fixture, put in
an action library beside its action, gives its located finding from lint alone unless only the built scene
can show it (reach, names MuJoCo already has, settling, the first column).
"""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest

from secrun.paths import ACTIONS, SCENES
from secrun.spec import lint_file
from secrun.spec.library import file_kind, lint_targets
from tests.support.data import DATA
from tests.support.expect import expectation

SCENE_FILES = sorted(SCENES.glob("*.yaml"))
INVALID_SCENES = sorted((DATA / "invalid_scenes").glob("*.yaml"))
#: Codes that only the built (MuJoCo) scene can show; lint leaves them to the run.
NEEDS_PHYSICS = {
    "out-of-reach",
    "precondition",
    "reserved-name",
    "cover-too-small",
    "too-wide",
    "unstable-object",
    "mujoco-warning",
    "loose-grip",
}


@pytest.mark.parametrize("path", SCENE_FILES, ids=[p.stem for p in SCENE_FILES])
def test_every_shipped_scene_lints_clean_as_a_scene(path: Path) -> None:
    assert file_kind(path, None) == "scene"
    assert lint_file(path) == []


def test_a_folder_lint_covers_the_actions_their_scenes_and_tasks() -> None:
    files, missing = lint_targets([ACTIONS])
    assert missing == []
    tasks = set((ACTIONS / "tasks").glob("*.yaml"))
    assert set(SCENE_FILES) | set(ACTIONS.glob("*.yaml")) | tasks == {p.resolve() for p in files}


@pytest.mark.parametrize(
    ("where", "data", "kind"),
    [
        ("lib/scenes/x.yaml", None, "scene"),  # unreadable, but in a scenes folder
        ("lib/scenes/x.yaml", {"name": "x", "sec": {}}, "scene"),  # the folder decides
        ("elsewhere/x.yaml", {"action": "put_on", "objects": {}}, "scene"),
        ("elsewhere/x.yaml", {"objects": {}}, "scene"),  # a scene that forgot its action:
        ("elsewhere/x.yaml", {"objects": {}, "sec": {}}, "action"),  # an action with a stray key
        ("elsewhere/x.yaml", {"name": "x"}, "action"),
        ("elsewhere/x.yaml", None, "action"),
    ],
)
def test_which_files_are_scenes(where: str, data: object, kind: str) -> None:
    assert file_kind(where, data) == kind


@pytest.mark.parametrize("path", INVALID_SCENES, ids=[p.stem for p in INVALID_SCENES])
def test_a_bad_scene_in_a_library_gives_its_finding_without_physics(path: Path, tmp_path: Path) -> None:
    expected = expectation(path)
    assert expected is not None
    for action in ACTIONS.glob("*.yaml"):
        shutil.copy(action, tmp_path)
    (tmp_path / "scenes").mkdir()
    scene = tmp_path / "scenes" / path.name
    shutil.copy(path, scene)
    findings = lint_file(scene)
    if expected.code in NEEDS_PHYSICS:
        assert findings == [], "\n".join(map(str, findings))
        return
    assert [(f.code, f.line, f.col) for f in findings] == [(expected.code, expected.line, expected.col)], (
        "\n".join(map(str, findings))
    )
    assert expected.fragment in findings[0].message


def test_a_scene_outside_a_library_is_checked_against_the_projects_action(tmp_path: Path) -> None:
    """As a run would find it: the action of that name in the project's actions/."""
    unbound = next(p for p in INVALID_SCENES if p.stem == "error_unbound_role")
    shutil.copy(unbound, tmp_path / "put_on_scene.yaml")
    (finding,) = lint_file(tmp_path / "put_on_scene.yaml")
    assert finding.code == "unbound-role" and f"{ACTIONS / 'put_on.yaml'}:" in finding.message


def test_a_scene_whose_action_is_nowhere_gets_the_file_checks_only(tmp_path: Path) -> None:
    unbound = next(p for p in INVALID_SCENES if p.stem == "error_unbound_role")
    (tmp_path / "juggle_scene.yaml").write_text(
        unbound.read_text().replace("action: put_on", "action: juggle")
    )
    assert lint_file(tmp_path / "juggle_scene.yaml") == []
    misspelt = next(p for p in INVALID_SCENES if p.stem == "error_unknown_key")
    (finding,) = lint_file(misspelt)
    assert finding.code == "unknown-key" and "valid keys: name, shape, size" in finding.message


def test_a_scene_whose_action_has_errors_is_not_blamed_for_them(tmp_path: Path) -> None:
    (tmp_path / "scenes").mkdir()
    shutil.copy(SCENES / "put_on.yaml", tmp_path / "scenes")
    (tmp_path / "put_on.yaml").write_text(
        (ACTIONS / "put_on.yaml").read_text().replace("N T T T N", "N T X T N")
    )
    assert lint_file(tmp_path / "scenes" / "put_on.yaml") == []
    assert [f.code for f in lint_file(tmp_path / "put_on.yaml")] == ["bad-row"]
