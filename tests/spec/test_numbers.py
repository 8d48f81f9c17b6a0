"""Numbers are numbers: every number, whole number and boolean of an action or scene file is taken as written.

YAML 1.1 reads ``yes``, ``on``, ``true`` as booleans and pydantic would have read those as 1.0 (``height:
yes`` was 1 m, ``retry: on`` one retry, lint clean); now they are refused where they stand, like a quoted
number. What reads as a number to anyone (``1e-3``, ``-0``, ``1_000``) is one, and a number YAML 1.1 reads
otherwise than it looks (``010`` is 8) is shown both ways.
"""

from __future__ import annotations

import pytest
from pydantic import ValidationError

from secrun.paths import ACTIONS, SCENES
from secrun.spec import Exert, Position, lint_text, load_text

PUT_ON = (ACTIONS / "put_on.yaml").read_text()
SCENE = (SCENES / "put_on.yaml").read_text()


def _action(height: str = "0.10", extra: str = "") -> list[str]:
    text = PUT_ON.replace(
        "above_obj1: {over: obj1, height: 0.10}", f"above_obj1: {{over: obj1, height: {height}}}"
    )
    assert text != PUT_ON or height == "0.10"
    return [f"{f.code}: {f.message}" for f in lint_text(text + extra, ACTIONS / "put_on.yaml")]


@pytest.mark.parametrize(
    ("written", "value"),
    [("1e-1", 0.1), ("5E-2", 0.05), (".5e-1", 0.05), ("-0", 0.0), ("0", 0.0), ("1", 1.0)],
)
def test_what_reads_as_a_number_is_one(written: str, value: float) -> None:
    assert load_text(f"height: {written}\n").data["height"] == value
    assert _action(written) == []


@pytest.mark.parametrize(
    ("written", "got"),
    [
        ("yes", "the boolean 'yes'"),
        ("on", "the boolean 'on'"),
        ("True", "the boolean 'True'"),
        ("'0.1'", "the string '0.1' (a number in quotes is text: remove the quotes)"),
        ('"1e-3"', 'the string "1e-3" (a number in quotes'),
        ("", "nothing (an empty value)"),
        ("~", "null (~)"),
    ],
)
def test_a_number_field_refuses_what_is_no_number(written: str, got: str) -> None:
    (finding,) = _action(written)
    assert finding.startswith(f"bad-type: positions.above_obj1.height: expected a number, got {got}")


@pytest.mark.parametrize(
    ("extra", "message"),
    [
        ("retry: on\n", "bad-type: retry: expected a whole number, got the boolean 'on'"),
        ("retry: 1.0\n", "bad-type: retry: expected a whole number, got 1.0"),
        ("retry: '2'\n", "bad-type: retry: expected a whole number, got the string '2'"),
        (
            "thresholds: {debounce: yes}\n",
            "bad-type: thresholds.debounce: expected a whole number, got the boolean",
        ),
    ],
)
def test_a_whole_number_field_refuses_booleans_fractions_and_strings(extra: str, message: str) -> None:
    (finding,) = _action(extra=extra)
    assert finding.startswith(message)


@pytest.mark.parametrize(
    ("written", "shown"),
    [
        ("010", "010 (read as 8)"),
        ("0x10", "0x10 (read as 16)"),
        ("1:30", "1:30 (read as 90)"),
        ("1e999", "1e999"),
    ],
)
def test_an_out_of_range_number_is_shown_as_written(written: str, shown: str) -> None:
    (finding,) = _action(written)
    assert finding.startswith(f"out-of-range: positions.above_obj1.height: {shown} is out of range")


@pytest.mark.parametrize(
    ("old", "new", "message"),
    [
        ("mass: 0.15", "mass: yes", "objects.obj1.mass: expected a number, got the boolean 'yes'"),
        (
            "friction: 0.8",
            "friction: '0.8'",
            "objects.obj1.friction: expected a number, got the string '0.8'",
        ),
        (
            "yaw: [-30, 30]",
            "yaw: [off, 30]",
            "randomize.obj1.yaw[0]: expected a number, got the boolean 'off'",
        ),
        ("mass: 0.15", "mass: 0.15\n    fixed: 1", "objects.obj1.fixed: expected true or false, got 1"),
    ],
)
def test_a_scene_refuses_them_alike(old: str, new: str, message: str) -> None:
    text = SCENE.replace(old, new, 1)
    assert text != SCENE
    (finding,) = lint_text(text, SCENES / "put_on.yaml")
    assert finding.code == "bad-type" and finding.message.startswith(message), str(finding)


def test_the_models_refuse_them_from_code_too() -> None:
    with pytest.raises(ValidationError, match="valid number"):
        Position.model_validate({"over": "obj1", "height": True})
    with pytest.raises(ValidationError, match="valid number"):
        Exert.model_validate({"force": "5"})
    assert Position.model_validate({"over": "obj1", "height": 1}).height == 1.0
