"""lint's ``type-similar`` warning: an action whose chain repeats another of its folder's, role by role,
unless either file says so (actions/README.md §10)."""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest

from secrun.cli import main
from secrun.paths import ACTIONS
from secrun.sec import RowMatch, load_sec, similarity
from secrun.sec.lint import REPEATS, lint_files


def _library(tmp_path: Path) -> Path:
    for path in ACTIONS.glob("*.yaml"):
        shutil.copy(path, tmp_path / path.name)
    return tmp_path


def _warned(folder: Path) -> dict[str, str]:
    found = lint_files(sorted(folder.glob("*.yaml")))
    assert all(f.is_warning for f in found), "\n".join(map(str, found))
    return {Path(f.path).stem: f.message for f in found if f.code == "type-similar"}


def test_the_shipped_library_names_its_repeats() -> None:
    assert _warned(ACTIONS) == {}


def test_a_new_file_that_repeats_an_action_is_reported_with_the_ones_it_repeats(tmp_path: Path) -> None:
    folder = _library(tmp_path)
    text = (ACTIONS / "put_on.yaml").read_text().replace("name: put_on", "name: my_put")
    (folder / "my_put.yaml").write_text(text)
    warned = _warned(folder)
    assert set(warned) == {"my_put", "put_on", "put_in"}
    assert warned["my_put"].startswith("type-similar to put_in (100 %) (also put_on 100 %): role by role")
    assert warned["my_put"].endswith("say so with type_similar: [put_in, put_on]")
    assert warned["put_on"].startswith("type-similar to my_put (100 %): ")
    # Said in the new file, it covers both sides of each pair.
    (folder / "my_put.yaml").write_text(text + "type_similar: [put_on, put_in]\n")
    assert _warned(folder) == {}


def test_a_repeat_named_on_one_side_is_not_reported_on_either(tmp_path: Path) -> None:
    folder = _library(tmp_path)
    poke = folder / "poke.yaml"
    poke.write_text(poke.read_text().replace("type_similar: [push]\n", ""))
    warned = _warned(folder)  # cut and chop still name push and poke
    assert set(warned) == {"poke", "push"}
    assert warned["push"].startswith("type-similar to poke (100 %): ")


def test_chains_that_share_only_the_grasp_are_not_repeats() -> None:
    below = [
        ("pick_place", "push"),  # ζ_t forgives pick_place's extra events
        ("push_to", "put_on"),
        ("put_on", "take_down"),
        ("cut", "stir"),
    ]
    for first, second in below:
        score = similarity(
            load_sec(ACTIONS / f"{first}.yaml"), load_sec(ACTIONS / f"{second}.yaml"), rows=RowMatch.LABELS
        )
        assert score.percent < REPEATS, (first, second, score)


def test_secrun_lint_and_the_dry_run_print_it(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    folder = _library(tmp_path)
    (folder / "my_put.yaml").write_text(
        (ACTIONS / "put_on.yaml").read_text().replace("name: put_on", "name: my_put")
    )
    assert main(["lint", str(folder)]) == 0
    err = capsys.readouterr()
    assert f"{folder / 'my_put.yaml'}:15:1: type-similar: warning: type-similar to put_in (100 %)" in err.out
    assert "3 warning(s) in 3 file(s)" in err.err
    assert main(["lint", "--strict", str(folder / "my_put.yaml")]) == 1
    capsys.readouterr()
    assert main([str(folder / "my_put.yaml")]) == 0
    assert "type-similar: warning: type-similar to put_in (100 %)" in capsys.readouterr().err
