"""``secrun compare`` and ``secrun library``: what they print, the heatmap, exit codes 0 / 2 with one line."""

from __future__ import annotations

import re
import shutil
from pathlib import Path

import pytest

from secrun.cli import main
from secrun.paths import ACTIONS
from secrun.report.heatmap import heatmap_figure
from secrun.sec import RowMatch, load_sec, similarity_matrix
from tests.support.data import INVALID


def _run(capsys: pytest.CaptureFixture[str], *argv: str) -> tuple[int, str, str]:
    code = main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


def test_compare_prints_the_percent_its_parts_and_the_rows(capsys: pytest.CaptureFixture[str]) -> None:
    code, out, err = _run(capsys, "compare", str(ACTIONS / "put_on.yaml"), str(ACTIONS / "take_down.yaml"))
    assert (code, err) == (0, "")
    assert "put_on ~ take_down, role-aware: 50.0 %" in out
    assert "spatial 50.0 %, temporal 50.0 %; below τ_E 65 %" in out
    assert re.search(r"obj1-obj2\s+.\s+N N N T T\s+.\s+obj1-obj2\s+.\s+T T N N N", out), out
    assert "transitions paired in order (put_on↔take_down): 1↔1, 2↔2, 3↔3, 4↔4" in out


def test_compare_role_free_matches_rows_whatever_their_labels(capsys: pytest.CaptureFixture[str]) -> None:
    code, out, _ = _run(
        capsys, "compare", "--free", str(ACTIONS / "put_on.yaml"), str(ACTIONS / "take_down.yaml")
    )
    assert code == 0
    assert "put_on ~ take_down, role-free, the paper's: 100.0 %" in out
    assert re.search(r"obj1-obj2\s+.\s+N N N T T\s+.\s+obj1-place\s+.\s+N N N T T", out), out
    code, out, _ = _run(capsys, "compare", "--roles", str(ACTIONS / "cut.yaml"), str(ACTIONS / "stir.yaml"))
    assert "cut ~ stir, role-aware: 25.0 %" in out
    # Rows that one chain asserts and the other does not care about have no partner.
    assert re.search(r"obj1-place\s+.\s+T T T\s+.\s+—", out), out
    assert re.search(r"—\s+.\s+.\s+obj1-obj2\s+.\s+T T T", out), out


@pytest.mark.parametrize(
    ("argv", "message"),
    [
        (["compare", "nowhere.yaml", str(ACTIONS / "cut.yaml")], "secrun: nowhere.yaml: no such file"),
        (
            ["compare", str(INVALID / "error_bad_row.yaml"), str(ACTIONS / "cut.yaml")],
            "error_bad_row.yaml:17:15: bad-row:",
        ),
        (
            ["compare", "--roles", "--free", str(ACTIONS / "cut.yaml"), str(ACTIONS / "cut.yaml")],
            "choose one",
        ),
        (["compare", str(ACTIONS / "cut.yaml")], "the following arguments are required: B"),
        (["library", "nowhere"], "secrun: nowhere: no such folder"),
        (["library", str(ACTIONS), "-o", "heat.jpg"], "-o heat.jpg: choose .png or .svg"),
        (["library", str(ACTIONS), "-o", "no/such/heat.png"], "the folder no/such does not exist"),
    ],
    ids=["missing", "invalid", "both", "one-file", "no-folder", "extension", "out-folder"],
)
def test_bad_input_is_one_line_and_exit_2(
    argv: list[str], message: str, capsys: pytest.CaptureFixture[str]
) -> None:
    code, out, err = _run(capsys, *argv)
    assert code == 2
    assert out == ""
    assert len(err.splitlines()) == 1 and message in err, err
    assert "Traceback" not in err


def test_a_folder_of_scenes_has_no_library(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    shutil.copy(ACTIONS / "scenes" / "put_on.yaml", tmp_path / "table.yaml")  # objects: and no sec:
    code, _, err = _run(capsys, "library", str(tmp_path))
    assert code == 2 and err == f"secrun: {tmp_path}: no action files (*.yaml) in it\n"


def test_library_prints_both_variants_and_writes_the_heatmap(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    out_file = tmp_path / "heat.png"
    code, out, err = _run(capsys, "library", str(ACTIONS), "-o", str(out_file))
    assert (code, err) == (0, "")
    assert "similarity [%], role-aware" in out and "similarity [%], role-free, the paper's" in out
    names = sorted(p.stem for p in ACTIONS.glob("*.yaml"))
    for k, name in enumerate(names, start=1):
        assert re.search(rf"^\s*{k} {name}\s", out, flags=re.MULTILINE), name
    # cut's row: role-aware 87.5 with chop, 100 with poke and push, 25 with stir.
    cut = next(line for line in out.splitlines() if re.match(r"\s*2 cut\s", line))
    assert cut.split()[2:] == [
        "87.5",
        "100.0",
        "37.5",
        "75.0",
        "100.0",
        "100.0",
        "50.0",
        "31.2",
        "31.2",
        "25.0",
        "31.2",
        "37.5",
    ]
    assert out_file.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert f"wrote {out_file}" in out


def test_library_one_variant(capsys: pytest.CaptureFixture[str]) -> None:
    code, out, _ = _run(capsys, "library", "--free", str(ACTIONS))
    assert code == 0 and "role-free" in out and "role-aware" not in out


def test_the_heatmap_has_a_panel_per_variant_and_a_cell_per_pair() -> None:
    chains = [load_sec(p) for p in sorted(ACTIONS.glob("*.yaml"))]
    matrices = {rows: similarity_matrix(chains, rows=rows) for rows in (RowMatch.LABELS, RowMatch.FREE)}
    fig = heatmap_figure([s.name for s in chains], matrices)
    panels = [ax for ax in fig.axes if ax.get_title()]
    assert [ax.get_title() for ax in panels] == ["role-aware [%]", "role-free, the paper's [%]"]
    assert all(len(ax.texts) == len(chains) ** 2 for ax in panels)
