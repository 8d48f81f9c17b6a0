"""`secrun graph`: the machine and its SEC as SVG, PNG and dot, for every action on disk."""

from __future__ import annotations

import re
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

from secrun.cli import main
from secrun.fsm import compile_file
from secrun.report.graph import change_labels, to_dot
from tests.support.data import REPO as ROOT

ACTIONS = sorted((ROOT / "actions").glob("*.yaml"))
PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"


@pytest.mark.parametrize("path", ACTIONS, ids=lambda p: p.stem)
def test_svg_is_written_and_names_every_state_and_change(path: Path, tmp_path: Path) -> None:
    out = tmp_path / "fsm.svg"
    assert main(["graph", str(path), "-o", str(out)]) == 0
    root = ET.parse(out).getroot()
    assert root.tag.endswith("svg")
    text = out.read_text()
    m = compile_file(path)
    # matplotlib writes text as glyph paths and keeps each string in a comment.
    for name in m.states:
        assert f"<!-- {name}" in text
    for i in range(m.last):
        for label in change_labels(m, i):
            assert f"<!-- {label} -->" in text
        for primitive in m.outputs[i]:
            assert f"<!-- {primitive.label} -->" in text


@pytest.mark.parametrize("path", ACTIONS, ids=lambda p: p.stem)
def test_png_is_written(path: Path, tmp_path: Path) -> None:
    out = tmp_path / "fsm.png"
    assert main(["graph", str(path), "-o", str(out)]) == 0
    data = out.read_bytes()
    assert data.startswith(PNG_SIGNATURE) and len(data) > 10_000


@pytest.mark.parametrize("path", ACTIONS, ids=lambda p: p.stem)
def test_dot_is_a_chain_with_waits_failure_exits_and_the_sec(path: Path, tmp_path: Path) -> None:
    out = tmp_path / "fsm.dot"
    assert main(["graph", str(path), "-o", str(out)]) == 0
    text = out.read_text()
    m = compile_file(path)
    assert text == to_dot(m)
    assert text.startswith(f'digraph "{m.name}" {{') and text.rstrip().endswith("}")
    assert text.count("{") == text.count("}") and text.count("<TR>") == 7
    edges = re.findall(r"^  (S\d+) -> (\w+) \[label=\"([^\"]*)\"", text, flags=re.M)
    chain = [(a, b) for a, b, _ in edges if a != b and b != "failure"]
    assert chain == list(zip(m.states, m.states[1:], strict=False))
    labels = [label.split("\\n") for a, b, label in edges if a != b]
    assert labels == [change_labels(m, i) for i in range(m.last)]
    assert len(re.findall(r"^  (S\d+) -> \1 ", text, flags=re.M)) == m.last
    assert len(re.findall(r"-> failure", text)) == m.last


@pytest.mark.parametrize("name", ["fsm.jpg", "fsm", "fsm.SVGZ"])
def test_unknown_extension_exits_2(name: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["graph", str(ROOT / "actions" / "put_on.yaml"), "-o", str(tmp_path / name)]) == 2
    assert "choose .svg, .png, .dot" in capsys.readouterr().err
    assert not (tmp_path / name).exists()


def test_svg_output_is_deterministic(tmp_path: Path) -> None:
    a, b = tmp_path / "a.svg", tmp_path / "b.svg"
    for out in (a, b):
        assert main(["graph", str(ROOT / "actions" / "put_on.yaml"), "-o", str(out)]) == 0
    assert a.read_text() == b.read_text()
