"""tests/ mirrors the packages: a folder per package of runtime/secrun/, a new package gets its folder.

Each folder is a package (so two folders may hold files of the same name), holds the tests of its package
(each imports it, or says here why it need not) and imports no other test file: what tests share is in
tests/support/ or a conftest.py. No test file sits at the top level but the few named here, which test no
one package.
"""

from __future__ import annotations

import ast
from pathlib import Path

from tests.support.data import REPO

RUNTIME = REPO / "runtime" / "secrun"
TESTS = REPO / "tests"
#: The packages of secrun: its folders with an ``__init__.py``.
PACKAGES = sorted(p.parent.name for p in RUNTIME.glob("*/__init__.py"))
#: The folders of tests/ that are no package of secrun's, and what each holds.
OTHER_FOLDERS = {
    "docs": "the README and the guides: what they say secrun does, it does",
    "robots": "robots/: each description checked against its model",
    "support": "helpers the folders share, and the sweeps; no tests",
    "data": "the fixtures on disk, read through tests/support/data.py",
}
#: The test files at the top level, and why each is there.
TOP_LEVEL = {
    "test_api.py": "secrun's top-level modules (api, paths, exceptions) and the layers between packages",
    "test_package.py": "the sdist and the wheel pyproject.toml builds",
    "test_layout.py": "this layout",
}
#: Test files that test their folder's package without importing it, and why.
NOT_IMPORTING = {
    "cli/test_cli_lint.py": "runs `secrun lint` as the installed console script",
    "sim/test_faults_containers.py": "drives sim/faults through whole runs, by the faults' strings",
}


def _folders() -> set[str]:
    return {p.name for p in TESTS.iterdir() if p.is_dir() and p.name != "__pycache__" and p.name[0] != "."}


def _test_files() -> list[Path]:
    return sorted(p for p in TESTS.rglob("test_*.py") if "data" not in p.relative_to(TESTS).parts)


def _imported(path: Path) -> set[str]:
    """Every module the file imports, and every ``module.name`` it imports from one."""
    found = set()
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.Import):
            found |= {alias.name for alias in node.names}
        elif isinstance(node, ast.ImportFrom) and node.module:
            found |= {node.module} | {f"{node.module}.{alias.name}" for alias in node.names}
    return found


def test_the_packages_are_found() -> None:
    assert {"spec", "sec", "fsm", "sim", "runs", "report", "cli", "testing"} <= set(PACKAGES)


def test_every_package_has_its_folder_of_tests() -> None:
    missing = [f"tests/{package}/" for package in PACKAGES if not list((TESTS / package).glob("test_*.py"))]
    assert missing == [], "a package of secrun without its folder of tests: put its tests there"


def test_every_folder_is_a_package_of_secrun_or_says_what_it_holds() -> None:
    assert _folders() - set(PACKAGES) - set(OTHER_FOLDERS) == set(), "name a new folder in OTHER_FOLDERS"
    assert set(OTHER_FOLDERS) <= _folders(), "OTHER_FOLDERS names a folder that is gone"


def test_no_test_file_sits_at_the_top_level_but_those_named() -> None:
    assert {p.name for p in TESTS.glob("test_*.py")} == set(TOP_LEVEL)


def test_every_folder_of_python_files_is_a_package() -> None:
    folders = {p.parent for p in TESTS.rglob("*.py") if "data" not in p.relative_to(TESTS).parts}
    assert sorted(str(f.relative_to(REPO)) for f in folders if not (f / "__init__.py").is_file()) == []


def test_no_test_file_imports_another() -> None:
    importing = {
        str(path.relative_to(TESTS)): others
        for path in _test_files()
        if (others := sorted(m for m in _imported(path) if m.rsplit(".", 1)[-1].startswith("test_")))
    }
    assert importing == {}, "move what they take from other test files into tests/support/ or a conftest.py"


def test_every_test_file_of_a_package_folder_imports_its_package() -> None:
    missing = [
        str(path.relative_to(TESTS))
        for package in PACKAGES
        for path in sorted((TESTS / package).glob("test_*.py"))
        if not any(m == f"secrun.{package}" or m.startswith(f"secrun.{package}.") for m in _imported(path))
    ]
    assert sorted(missing) == sorted(NOT_IMPORTING), "a test of another package, or name it in NOT_IMPORTING"
