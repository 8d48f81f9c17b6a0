"""`secrun init DIR` copies the shipped library out for editing, and a shipped action runs by its name."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from secrun.cli import main
from secrun.paths import ACTIONS, SCHEMAS, action_file, shipped_actions

#: An editor's schema line, as every action and scene file opens.
SCHEMA_LINE = re.compile(r"^# yaml-language-server: \$schema=(\S+)$", re.MULTILINE)


@pytest.fixture
def library(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> Path:
    folder = tmp_path / "lib"
    assert main(["init", str(folder)]) == 0
    capsys.readouterr()
    return folder


def test_the_copy_holds_every_action_scene_and_schema(library: Path) -> None:
    for source in (ACTIONS, SCHEMAS):
        shipped = {
            p.relative_to(source) for p in source.rglob("*") if p.is_file() and "__pycache__" not in p.parts
        }
        copied = {
            p.relative_to(library / source.name) for p in (library / source.name).rglob("*") if p.is_file()
        }
        assert copied == shipped, source.name


def test_every_schema_line_of_the_copy_resolves_in_it(library: Path) -> None:
    files = sorted(library.rglob("*.yaml"))
    assert len(files) >= 2 * len(shipped_actions())
    for path in files:
        target = SCHEMA_LINE.search(path.read_text())
        assert target is not None, f"{path} opens with no $schema line"
        resolved = (path.parent / target[1]).resolve()
        assert resolved.is_file() and resolved.is_relative_to(library), (
            f"{path}: {target[1]} does not resolve"
        )


def test_the_copy_lints_clean_and_its_action_compiles(
    library: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    assert main(["lint", "--strict", str(library)]) == 0
    assert capsys.readouterr().out == ""
    assert main([str(library / "actions" / "put_on.yaml")]) == 0


def test_an_empty_folder_is_filled(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["init", str(tmp_path)]) == 0
    assert (tmp_path / "actions" / "scenes" / "put_on.yaml").is_file()
    out = capsys.readouterr().out
    assert f"{len(shipped_actions())} actions" in out and f"secrun lint {tmp_path}" in out


@pytest.mark.parametrize(
    ("make", "message"),
    [
        (lambda d: (d / "keep.txt").write_text("mine"), "is not empty"),
        (lambda d: d.rmdir() or d.write_text("a file"), "is a file"),
        (lambda d: d.rmdir(), "does not exist (none is created)"),
    ],
    ids=["not-empty", "a-file", "no-parent"],
)
def test_a_folder_it_cannot_fill_is_refused_with_one_line(
    make, message: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    target = tmp_path / "lib"
    target.mkdir()
    make(target)
    folder = target / "sub" if message.startswith("does not exist") else target
    before = sorted(tmp_path.rglob("*"))
    assert main(["init", str(folder)]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and message in err, err
    assert sorted(tmp_path.rglob("*")) == before, "a refused init wrote something"


def test_a_bare_name_is_the_shipped_action_unless_a_file_has_it(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.chdir(tmp_path)
    assert action_file("put_on") == ACTIONS / "put_on.yaml"
    # Anything that looks like a path is one: a shipped action is only ever named bare.
    assert action_file("put_on.yaml") == Path("put_on.yaml")
    assert action_file("lib/put_on") == Path("lib/put_on")
    Path("put_on").write_text("")
    assert action_file("put_on") == Path("put_on")


def test_a_shipped_action_is_shown_by_its_name_from_any_folder(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    monkeypatch.chdir(tmp_path)
    monkeypatch.setenv("COLUMNS", "200")
    assert main(["put_on"]) == 0
    assert "put_on: 5 states" in capsys.readouterr().out


def test_an_unknown_name_lists_the_commands_and_the_shipped_actions(
    capsys: pytest.CaptureFixture[str],
) -> None:
    assert main(["put_onn"]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1, err
    assert "put_onn: no such action file (nor a command: batch, " in err
    assert f"nor a shipped action: {', '.join(shipped_actions())})" in err
