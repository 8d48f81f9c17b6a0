"""The guides say what the code does: every finding code the code can raise is listed in a guide, and the
scenes guide states the workspace the reach check uses.

The codes are read from the source itself (the code argument of every ``error(...)``, ``_fail(...)``,
``_warning(...)`` and ``SpecError(...)`` call, and the constants such an argument names), so a new code
fails here until actions/README.md §10 or actions/scenes/README.md lists it.
"""

from __future__ import annotations

import ast
import re
from collections.abc import Iterator
from pathlib import Path

import pytest

from secrun.paths import ACTIONS, ROOT
from secrun.spec.robot import load_robot

PACKAGE = ROOT / "runtime" / "secrun"
GUIDES = (
    ACTIONS / "README.md",
    ACTIONS / "scenes" / "README.md",
    ACTIONS / "tasks" / "README.md",
    ROOT / "robots" / "README.md",
)
#: Calls that take a finding code, and the position of the code among their arguments.
CODE_ARGUMENT = {"error": 1, "_fail": 1, "_warning": 2, "SpecError": 3}
CODE = re.compile(r"^[a-z]+(-[a-z]+)*$")


def _strings(node: ast.expr, assigned: dict[str, set[str]]) -> set[str]:
    """The string constants an argument can be: a literal, either side of ``a if c else b``, or a name."""
    if isinstance(node, ast.Constant) and isinstance(node.value, str):
        return {node.value}
    if isinstance(node, ast.IfExp):
        return _strings(node.body, assigned) | _strings(node.orelse, assigned)
    if isinstance(node, ast.Name):
        return assigned.get(node.id, set())
    return set()


def _assignments(tree: ast.Module) -> dict[str, set[str]]:
    """Name -> the string constants assigned to it anywhere in the module (tuple unpacking included)."""
    out: dict[str, set[str]] = {}
    for node in ast.walk(tree):
        if not isinstance(node, ast.Assign):
            continue
        for target in node.targets:
            pairs = (
                zip(target.elts, node.value.elts, strict=False)
                if isinstance(target, ast.Tuple) and isinstance(node.value, ast.Tuple)
                else [(target, node.value)]
            )
            for name, value in pairs:
                if isinstance(name, ast.Name):
                    out.setdefault(name.id, set()).update(_strings(value, {}))
    return out


def codes_in_code() -> Iterator[tuple[str, str]]:
    """(code, file:line) of every finding code the package can raise."""
    for path in sorted(PACKAGE.rglob("*.py")):
        tree = ast.parse(path.read_text(), str(path))
        assigned = _assignments(tree)
        for node in ast.walk(tree):
            if not isinstance(node, ast.Call):
                continue
            func = node.func
            name = getattr(func, "attr", getattr(func, "id", ""))
            index = CODE_ARGUMENT.get(name)
            if index is None or len(node.args) <= index:
                continue
            for code in _strings(node.args[index], assigned):
                if CODE.match(code):
                    yield code, f"{path.relative_to(ROOT)}:{node.lineno}"


def test_the_code_scan_finds_the_codes() -> None:
    found = {code for code, _ in codes_in_code()}
    assert len(found) > 50, sorted(found)
    # One of each way a code is written: literal, a name unpacked from a tuple, a warning, a scene check.
    assert {"bad-row", "reserved-name", "no-retreat", "unstable-object", "precondition", "too-deep"} <= found


@pytest.mark.parametrize("code", sorted({code for code, _ in codes_in_code()}))
def test_every_code_is_in_a_guide(code: str) -> None:
    where = sorted({w for c, w in codes_in_code() if c == code})
    listed = [g.relative_to(ROOT) for g in GUIDES if f"`{code}`" in g.read_text()]
    assert listed, f"{code} (raised at {', '.join(where)}) is in neither guide's list of codes"


def _workspace_in(guide: Path) -> tuple[float, ...]:
    text = " ".join(guide.read_text().split())
    match = re.search(
        r"x from (\d+\.\d+) to (\d+\.\d+) m and y from (-?\d+\.\d+) to (-?\d+\.\d+) m "
        r"in the robot base's frame, tops at most (\d+\.\d+) m above it",
        text,
    )
    assert match, f"{guide.relative_to(ROOT)} does not state the workspace as the test reads it"
    return tuple(float(v) for v in match.groups())


def test_the_scenes_guide_states_the_workspace_the_reach_check_uses() -> None:
    stated = _workspace_in(ACTIONS / "scenes" / "README.md")
    workspace = load_robot().workspace  # the default robot's, which the guide describes
    assert stated == (*workspace.x, *workspace.y, workspace.max_height)


# --- the ranges the scenes guide states are the models' -------------------------------------------------

#: A row of the guide's ranges table: the keys, then "LOW to HIGH".
_RANGE_ROW = re.compile(r"^\| (?P<keys>`[^|]+) \| (?P<low>-?[\d.]+) to (?P<high>-?[\d.]+)\b")


def _bounds(schema: dict) -> tuple[float, float]:
    """The lowest minimum and the highest maximum anywhere in a property's schema (items included)."""
    found: dict[str, list[float]] = {"low": [], "high": []}

    def walk(node: object) -> None:
        if isinstance(node, dict):
            for key, value in node.items():
                if key in ("minimum", "exclusiveMinimum"):
                    found["low"].append(value)
                elif key in ("maximum", "exclusiveMaximum"):
                    found["high"].append(value)
                else:
                    walk(value)
        elif isinstance(node, list):
            for value in node:
                walk(value)

    walk(schema)
    return min(found["low"]), max(found["high"])


def _property(path: str) -> dict:
    """The scene schema's property at a guide key path (``objects.ROLE.mass``, ``randomize.ROLE.yaw``)."""
    from secrun.spec.scene import Scene

    schema = Scene.model_json_schema(by_alias=True)
    defs = schema["$defs"]
    node = schema
    for part in path.split("."):
        if part == "ROLE":
            part = "obj1"
        while "properties" not in node:
            ref = next(o["$ref"] for o in node.get("anyOf", [node]) if "$ref" in o)
            node = defs[ref.rsplit("/", 1)[1]]
        node = node["properties"][part]
    return node


def test_the_scenes_guide_states_the_ranges_the_models_bound() -> None:
    guide = (ACTIONS / "scenes" / "README.md").read_text().splitlines()
    rows = [m for line in guide if (m := _RANGE_ROW.match(line))]
    assert len(rows) >= 12, "the ranges table of actions/scenes/README.md"
    for row in rows:
        for key in re.findall(r"`([^`]+)`", row["keys"]):
            low, high = _bounds(_property(key))
            assert (low, high) == (float(row["low"]), float(row["high"])), f"{key}: the guide says {row[0]}"
