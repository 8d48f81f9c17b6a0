"""Every fixture in tests/data/invalid/ fails with exactly the located finding its first line expects.

A fixture opens with ``# expect: CODE LINE:COL MESSAGE-FRAGMENT`` and ``# fault: what is wrong``; adding a
file adds its tests. The fixture's ``name`` is its stem, so the fault is the only finding.
"""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from secrun.exceptions import SpecError
from secrun.spec import lint_file, load_action
from tests.support.data import INVALID
from tests.support.expect import documented_codes, expectation

FIXTURES = sorted(INVALID.glob("*.y*ml"))


def test_at_least_30_distinct_faults() -> None:
    assert len(FIXTURES) >= 30, f"only {len(FIXTURES)} fixtures in {INVALID}"


@pytest.mark.parametrize("path", FIXTURES, ids=[p.stem for p in FIXTURES])
def test_fixture_has_an_expectation(path: Path) -> None:
    assert re.fullmatch(r"error_[a-z0-9_]+", path.stem), f"{path.name}: name it error_<reason>.yaml"
    assert expectation(path) is not None, (
        f"{path.name}: the first line must be '# expect: CODE LINE:COL MESSAGE-FRAGMENT'"
    )


@pytest.mark.parametrize("path", FIXTURES, ids=[p.stem for p in FIXTURES])
def test_fixture_fails_with_its_located_finding(path: Path) -> None:
    expected = expectation(path)
    assert expected is not None
    findings = lint_file(path)
    assert [f.code for f in findings] == [expected.code], "\n".join(map(str, findings))
    (finding,) = findings
    assert (finding.line, finding.col) == (expected.line, expected.col), str(finding)
    assert expected.fragment in finding.message, str(finding)
    assert str(finding).startswith(f"{path}:{expected.line}:{expected.col}: {expected.code}: ")


@pytest.mark.parametrize("path", FIXTURES, ids=[p.stem for p in FIXTURES])
def test_load_action_raises_the_same_located_error(path: Path) -> None:
    expected = expectation(path)
    assert expected is not None
    with pytest.raises(SpecError, match=re.escape(expected.fragment)) as info:
        load_action(path)
    assert (info.value.code, info.value.line, info.value.col) == (expected.code, expected.line, expected.col)


def test_every_documented_code_has_a_fixture() -> None:
    documented = documented_codes(warnings=False)
    assert len(documented) > 30
    covered = {e.code for p in FIXTURES if (e := expectation(p))}
    # An unreadable file cannot be committed; tests/cli/test_cli_lint.py checks that code. No file should make
    # secrun fail, so internal-error has no fixture; tests/spec/test_internal_error.py provokes it.
    assert documented - covered - {"unreadable", "internal-error"} == set()
    assert covered - documented == set(), "a code the fixtures produce is missing from actions/README.md"
