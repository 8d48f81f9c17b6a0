"""Compiling actions into Moore machines, and the second pass that rejects machines that cannot work."""

from __future__ import annotations

import dataclasses
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

import secrun.fsm
from secrun.exceptions import CompileError
from secrun.fsm import Machine, check_machine, compile_action, compile_file
from secrun.spec import Action, RelationType, RelationValue, load_action
from tests.support.data import REPO

ACTIONS = sorted((REPO / "actions").glob("*.yaml"))
PUT_ON = REPO / "actions" / "put_on.yaml"


def test_public_names_resolve() -> None:
    for name in secrun.fsm.__all__:
        assert getattr(secrun.fsm, name) is not None


@pytest.mark.parametrize("path", ACTIONS, ids=lambda p: p.stem)
def test_every_action_compiles_to_its_sec(path: Path) -> None:
    action = load_action(path)
    m = compile_file(path)
    assert m.name == action.name and m.source == str(path)
    assert m.states == tuple(f"S{i}" for i in range(1, action.n_states + 1))
    assert m.columns == action.sec.columns()
    assert m.mask == tuple(r.type is not RelationType.DONT_CARE for r in action.relations.rows())
    assert m.outputs == tuple(action.outputs(i) for i in range(1, action.n_states + 1))
    assert m.outputs[-1] == ()
    assert m.timeouts == tuple(action.timeout_of(i) for i in range(1, action.n_states + 1))
    assert (m.debounce, m.settle, m.retry) == (action.thresholds.debounce, action.timing.settle, action.retry)
    assert m.s1 == 0


@pytest.mark.parametrize("path", ACTIONS, ids=lambda p: p.stem)
def test_f1_follows_equation_one_with_dont_care_masked(path: Path) -> None:
    m = compile_file(path)
    for i in range(m.last):
        assert m.f1(i, m.columns[i + 1]) == i + 1
        assert m.f1(i, m.columns[i]) == i
        # dont_care rows may read anything
        scrambled = tuple(RelationValue.A if not m.mask[r] else v for r, v in enumerate(m.columns[i + 1]))
        assert m.f1(i, scrambled) == i + 1
        # any watched row off the next column keeps the state
        for r in m.watched:
            off = list(m.columns[i + 1])
            off[r] = next(v for v in RelationValue if v is not off[r])
            assert m.f1(i, tuple(off)) == i
        # only one step at a time
        if i + 2 <= m.last:
            assert m.f1(i, m.columns[i + 2]) in (i, i + 1)
    assert m.f1(m.last, m.columns[m.last]) == m.last
    assert all(m.f2(i) is m.outputs[i] for i in range(m.n_states))


def _put_on(**changes: object) -> Action:
    data = yaml.safe_load(PUT_ON.read_text())
    for dotted, value in changes.items():
        node = data
        *path, key = dotted.split("__")
        for part in path:
            node = node[part]
        node[key] = value
    return Action.model_validate(data)


@pytest.mark.parametrize(
    ("changes", "match"),
    [
        ({"sec__obj1-place": "T T T N N"}, r"bad\.yaml: S3: equals S2 on every watched row"),
        (
            {"sec__obj2-place": "T T T N T"},
            r"bad\.yaml: S4: R6 r\(obj2,place\) \(constant, vision\) is constant",
        ),
        (
            {
                "relations__obj1-obj2": ["dont_care", "vision"],
                "relations__obj1-place": ["dont_care", "vision"],
                "relations__tool-obj1": ["dont_care", "tactile"],
                "relations__obj2-place": ["dont_care", "vision"],
            },
            r"bad\.yaml: every relation is dont_care",
        ),
        ({"relations__tool-obj2": ["variable", "vision"]}, r"bad\.yaml: R2 r\(tool,obj2\) .* never changes"),
        ({"states__S5": [{"move": "home"}]}, r"bad\.yaml: S5: the final state's output must be empty"),
        ({"states__S7": [{"move": "home"}]}, r"bad\.yaml: S7: outputs for a state the SEC does not have"),
        ({"states__S2": []}, r"bad\.yaml: S2: no outputs"),
        (
            {
                "sec__tool-obj1": "N T T T",
            },
            r"bad\.yaml: the SEC rows have different lengths",
        ),
    ],
)
def test_a_machine_that_cannot_work_is_a_located_compile_error(changes: dict, match: str) -> None:
    with pytest.raises(CompileError, match=match):
        compile_action(_put_on(**changes), source="bad.yaml")


def test_check_machine_rejects_a_mask_that_disagrees_with_the_types() -> None:
    m = compile_file(PUT_ON)
    broken = dataclasses.replace(m, mask=(True,) * 6)
    with pytest.raises(CompileError, match=r"the mask of R2 r\(tool,obj2\) \(dont_care, vision\) disagrees"):
        check_machine(broken)


def test_machine_is_frozen() -> None:
    m = compile_file(PUT_ON)
    assert isinstance(m, Machine)
    with pytest.raises(dataclasses.FrozenInstanceError):
        m.settle = 1.0  # type: ignore[misc]


@pytest.mark.parametrize("module", ["secrun.fsm", "secrun.testing"])
def test_the_fsm_layer_imports_no_physics_and_no_lower_layer(module: str) -> None:
    code = (
        f"import sys, {module}; "
        "bad = sorted(m for m in sys.modules if m.split('.')[0] in ('mujoco', 'pinocchio', 'mink') "
        "or m.startswith(('matplotlib', 'secrun.sim', 'secrun.report', 'secrun.cli'))); print(bad)"
    )
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert result.stdout.strip() == "[]"
