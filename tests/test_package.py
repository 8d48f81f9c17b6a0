"""secrun installs as a wheel that runs from any folder: the robot model, the schemas and the shipped
action library are package data, and the sdist holds the project and nothing lying beside it.

The sdist and the wheel are built from this checkout with no index to fetch from (``python -m build
--no-isolation``: build and hatchling come with the test extra; the wheel is built from the sdist, so the
sdist is shown to carry what the wheel needs). The wheel is installed into a new venv that has no secrun and
reads the dependencies from this interpreter's site-packages through a ``.pth`` file (a venv's
``--system-site-packages`` would give the base interpreter's, which need not have MuJoCo); every command
runs from an empty folder, and ``import secrun`` there is the wheel's, not the checkout's. The README's
failure-injection example is run there too, copied alone into an empty project, as a user runs it.
"""

from __future__ import annotations

import os
import re
import shutil
import subprocess
import sys
import sysconfig
import tarfile
import zipfile
from pathlib import Path

import pytest

from secrun.paths import ACTIONS, ROBOTS, ROOT, SCHEMAS

#: Where the wheel keeps the data folders (secrun.paths reads them there).
DATA = "secrun/_data"
#: Folders that must never be in a distribution.
NEVER = {".venv", ".git", "__pycache__", ".pytest_cache", ".hypothesis", ".ruff_cache", ".mypy_cache", "dist"}


@pytest.fixture(scope="module")
def dists(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, Path]:
    """The sdist and the wheel built from this checkout."""
    out = tmp_path_factory.mktemp("dist")
    build = [sys.executable, "-m", "build", "--no-isolation", "--outdir", str(out), str(ROOT)]
    result = subprocess.run(build, capture_output=True, text=True, timeout=300, check=False)
    assert result.returncode == 0, result.stdout + result.stderr
    (sdist,) = out.glob("secrun-*.tar.gz")
    (wheel,) = out.glob("secrun-*.whl")
    return sdist, wheel


@pytest.fixture(scope="module")
def venv(dists: tuple[Path, Path], tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A new venv with the wheel installed (no dependencies: they come from this interpreter's)."""
    env = tmp_path_factory.mktemp("venv")
    subprocess.run([sys.executable, "-m", "venv", "--without-pip", str(env)], check=True, timeout=120)
    python = env / "bin" / "python"
    site = subprocess.run(
        [python, "-c", "import sysconfig; print(sysconfig.get_paths()['purelib'])"],
        capture_output=True,
        text=True,
        check=True,
    ).stdout.strip()
    outer = dict.fromkeys(sysconfig.get_paths()[k] for k in ("purelib", "platlib"))
    # addsitedir also runs the outer .pth files (Pinocchio's cmeel prefix); they append to sys.path, after
    # the venv's own site-packages, so the wheel's secrun comes first.
    lines = [f"import site; site.addsitedir({path!r})" for path in outer]
    Path(site, "outer_site_packages.pth").write_text("\n".join(lines) + "\n")
    install = [sys.executable, "-m", "pip", "--python", str(python), "install", "--no-deps", "--no-index"]
    result = subprocess.run(
        [*install, str(dists[1])], capture_output=True, text=True, timeout=300, check=False
    )
    assert result.returncode == 0, result.stdout + result.stderr
    return env


def _run(venv: Path, cwd: Path, *argv: str) -> subprocess.CompletedProcess[str]:
    """A command of the venv's bin/, run in ``cwd`` with none of the checkout's environment."""
    env = {k: v for k, v in os.environ.items() if k not in ("SECRUN_ROOT", "PYTHONPATH", "VIRTUAL_ENV")}
    command = [str(venv / "bin" / argv[0]), *argv[1:]]
    return subprocess.run(command, cwd=cwd, env=env, capture_output=True, text=True, timeout=300, check=False)


def _shipped(folder: Path) -> set[str]:
    """The data files of one of the checkout's folders, as the wheel names them."""
    return {
        f"{DATA}/{p.relative_to(ROOT).as_posix()}"
        for p in folder.rglob("*")
        if p.is_file() and not NEVER & set(p.relative_to(ROOT).parts)
    }


def test_the_wheel_holds_the_robot_model_the_schemas_and_the_library(dists: tuple[Path, Path]) -> None:
    names = set(zipfile.ZipFile(dists[1]).namelist())
    for folder in (ROBOTS, SCHEMAS, ACTIONS):
        missing = _shipped(folder) - names
        assert not missing, f"the wheel lacks {sorted(missing)}"
    assert f"{DATA}/robots/kuka_lwr4/lwr4.xml" in names
    assert f"{DATA}/actions/scenes/put_on.yaml" in names
    assert "secrun/paths.py" in names and "secrun/py.typed" in names
    stray = sorted(n for n in names if not n.startswith(("secrun/", "secrun-")) or NEVER & set(n.split("/")))
    assert stray == [], f"the wheel holds what is no part of the package: {stray}"


def test_the_sdist_holds_the_project_and_no_venv_or_caches(dists: tuple[Path, Path]) -> None:
    with tarfile.open(dists[0]) as sdist:
        names = {n.split("/", 1)[1] for n in sdist.getnames() if "/" in n}
    for needed in ("pyproject.toml", "README.md", "runtime/secrun/__init__.py", "actions/put_on.yaml"):
        assert needed in names, f"the sdist lacks {needed}"
    stray = sorted(n for n in names if NEVER & set(n.split("/")))
    assert stray == [], f"the sdist holds {stray[:10]}"


def test_import_secrun_in_the_venv_is_the_wheel(venv: Path, tmp_path: Path) -> None:
    result = _run(venv, tmp_path, "python", "-c", "import secrun, secrun.paths; print(secrun.__file__)")
    assert result.returncode == 0, result.stderr
    where = Path(result.stdout.strip())
    assert where.is_relative_to(venv), f"secrun came from {where}, not the installed wheel"
    assert not where.is_relative_to(ROOT)


def test_the_installed_wheel_runs_a_shipped_action_by_name_from_an_empty_folder(
    venv: Path, tmp_path: Path
) -> None:
    shown = _run(venv, tmp_path, "secrun", "put_on")
    assert shown.returncode == 0, shown.stderr
    assert "put_on: 5 states" in shown.stdout
    ran = _run(venv, tmp_path, "secrun", "put_on", "--scene")
    assert ran.returncode == 0, ran.stdout + ran.stderr
    assert "success" in ran.stdout
    assert list(tmp_path.iterdir()) == [], "the run left files in the working folder"


def test_the_installed_wheel_copies_its_library_out_and_the_copy_lints_and_runs(
    venv: Path, tmp_path: Path
) -> None:
    init = _run(venv, tmp_path, "secrun", "init", "lib")
    assert init.returncode == 0, init.stderr
    lint = _run(venv, tmp_path, "secrun", "lint", "lib")
    assert lint.returncode == 0, lint.stdout + lint.stderr
    assert lint.stdout == "", lint.stdout
    ran = _run(venv, tmp_path, "secrun", "lib/actions/put_on.yaml", "--scene")
    assert ran.returncode == 0, ran.stdout + ran.stderr
    again = _run(venv, tmp_path, "secrun", "init", "lib")
    assert again.returncode == 2
    assert again.stderr.count("\n") == 1 and "lib is not empty" in again.stderr, again.stderr


def test_the_readmes_failure_injection_example_passes_in_an_empty_project_with_only_the_wheel(
    venv: Path, tmp_path: Path
) -> None:
    """The example copied alone into a project's tests/ and pytest run from the project's root: the plugin
    and the shipped put_on come from the wheel, and no file of the checkout is in reach."""
    example = ROOT / "examples" / "test_put_on_faults.py"
    (tmp_path / "tests").mkdir()
    shutil.copy(example, tmp_path / "tests")
    ran = _run(venv, tmp_path, "python", "-m", "pytest", "-q", "-p", "no:xdist", "-p", "no:cacheprovider")
    tests = len(re.findall(r"^def test_", example.read_text(), flags=re.MULTILINE))
    assert ran.returncode == 0 and f"{tests} passed" in ran.stdout, ran.stdout + ran.stderr
    left = sorted(
        p.relative_to(tmp_path).as_posix() for p in tmp_path.rglob("*") if "__pycache__" not in p.parts
    )
    assert left == ["tests", "tests/test_put_on_faults.py"], f"the runs left files in the project: {left}"
