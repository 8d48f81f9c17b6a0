"""report/confusion.py: the counts and accuracy of (expected, given) labels, and the picture of them."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from secrun.exceptions import SecrunError
from secrun.report.confusion import confusion, write_confusion


def test_counts_rows_expected_columns_given() -> None:
    pairs = [
        ("push", "push"),
        ("push", "Unknown"),
        ("hide", "hide"),
        ("Unknown", "Unknown"),
        ("hide", "missed"),
    ]
    matrix = confusion(pairs, ["push", "hide"])
    assert matrix.expected == ("push", "hide", "Unknown")
    assert matrix.given == ("push", "hide", "Unknown", "missed")
    assert matrix.counts.tolist() == [[1, 0, 1, 0], [0, 1, 0, 1], [0, 0, 1, 0]]
    assert matrix.accuracy == pytest.approx(3 / 5)
    assert matrix.counts.sum() == len(pairs)


def test_the_picture_is_written(tmp_path: Path) -> None:
    matrix = confusion([("a", "a"), ("a", "b"), ("b", "b")])
    out = write_confusion(matrix, tmp_path / "c.png")
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    svg = write_confusion(matrix, tmp_path / "c.svg").read_text(encoding="utf-8")
    assert svg.lstrip().startswith("<?xml") and "<svg" in svg
    assert np.isclose(matrix.accuracy, 2 / 3)


def test_another_extension_is_refused(tmp_path: Path) -> None:
    with pytest.raises(SecrunError, match="choose .png, .svg"):
        write_confusion(confusion([("a", "a")]), tmp_path / "c.jpg")
