"""secrun's public names resolve, and each layer imports only the layers above it (docs/design.md §2)."""

from __future__ import annotations

import importlib
import pkgutil
import re
import subprocess
import sys

import pytest

import secrun
from secrun.paths import ROOT

#: secrun itself and every module or package directly under it (cli is wiring, not API).
MODULES = ["secrun"] + sorted(
    f"secrun.{m.name}" for m in pkgutil.iter_modules(secrun.__path__) if m.name not in ("cli", "__main__")
)
#: What the spec layer must never pull in: the other layers and the physics stack.
FORBIDDEN_FOR_SPEC = (
    "secrun.sec",
    "secrun.fsm",
    "secrun.sim",
    "secrun.report",
    "secrun.cli",
    "mujoco",
    "pinocchio",
    "mink",
)
#: Modules that are no public API of names, so declare no ``__all__``, and why. Every other module must.
WITHOUT_ALL = {
    "secrun.exceptions": "its errors are the API of `secrun` itself, which re-exports them in its __all__",
    "secrun.paths": "the project's folders, for the CLI and the tests; not a user-facing API",
    "secrun.runs": "a namespace: its submodules are imported on use, so importing it loads no physics",
    "secrun.report": "a namespace: its submodules are imported on use, so reading a trace skips matplotlib",
}


@pytest.mark.parametrize("name", MODULES)
def test_public_names_resolve(name: str) -> None:
    module = importlib.import_module(name)
    public = getattr(module, "__all__", None)
    if public is None:
        assert name in WITHOUT_ALL, f"{name} declares no __all__ (or add it to WITHOUT_ALL, saying why)"
        return
    missing = [n for n in public if not hasattr(module, n)]
    assert missing == [], f"{name}.__all__ names that do not exist: {missing}"
    assert len(set(public)) == len(public), f"{name}.__all__ lists a name twice"


def test_the_exemptions_from_all_are_real_modules() -> None:
    assert set(WITHOUT_ALL) <= set(MODULES), set(WITHOUT_ALL) - set(MODULES)


def test_the_spec_api() -> None:
    from secrun import spec

    expected = {
        "Action",
        "Position",
        "Move",
        "Exert",
        "Open",
        "Close",
        "Grasp",
        "Ungrasp",
        "RelationValue",
        "RelationType",
        "Role",
        "Sensor",
        "PAIRS",
        "PAIR_NAMES",
        "pair_label",
        "load_action",
        "load_file",
        "load_text",
        "lint_file",
        "lint_document",
        "lint_action",
        "validate",
    }
    assert expected <= set(spec.__all__)


def test_errors_are_secrun_errors() -> None:
    assert issubclass(secrun.SpecError, secrun.SecrunError)
    assert issubclass(secrun.SpecError, ValueError)


@pytest.mark.parametrize(
    ("module", "forbidden"),
    [
        ("secrun.spec", FORBIDDEN_FOR_SPEC),
        # The spec layer imports every primitive file for its model; a file's behaviour reaches the
        # simulation only when it runs (secrun.spec.primitive.lazy_import).
        ("secrun.primitives", FORBIDDEN_FOR_SPEC),
        # The chains are values: numpy and the spec layer, no machine, no physics (docs/design.md §2).
        ("secrun.sec", tuple(m for m in FORBIDDEN_FOR_SPEC if m != "secrun.sec")),
        # `secrun lint` runs in pre-commit hooks: it must not pay for loading the physics stack (it compares
        # chains for type-similar, so it loads secrun.sec: numpy and the spec layer).
        (
            "secrun.cli.commands.lint",
            tuple(m for m in FORBIDDEN_FOR_SPEC if m not in ("secrun.cli", "secrun.sec")),
        ),
        # The simulated world is driven by the fsm layer; reporting and wiring sit below it.
        ("secrun.sim", ("secrun.runs", "secrun.report", "secrun.cli")),
        # Runs of actions, tasks, batches and suites sit on the world; reports and wiring below them.
        ("secrun.runs", ("secrun.report", "secrun.cli")),
        ("secrun.report", ("secrun.cli",)),
    ],
)
def test_layers_import_only_what_they_may(module: str, forbidden: tuple[str, ...]) -> None:
    # A package is imported with every submodule (but a __main__), since a package's __init__ may load
    # its parts lazily and so hide what they import.
    code = (
        "import importlib, pkgutil, sys\n"
        f"top = importlib.import_module({module!r})\n"
        "for info in pkgutil.walk_packages(getattr(top, '__path__', []), top.__name__ + '.'):\n"
        "    if not info.name.endswith('.__main__'):\n"
        "        importlib.import_module(info.name)\n"
        f"bad = sorted(m for m in sys.modules if any("
        f"m == f or m.startswith(f + '.') for f in {forbidden!r}))\n"
        "print(' '.join(bad))\n"
    )
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert result.stdout.strip() == "", f"importing {module} loads {result.stdout.strip()}"


def test_import_secrun_offers_load_compile_run_and_loads_them_on_use() -> None:
    # What a user's script needs is at the top, and `import secrun` alone loads neither models nor physics.
    code = (
        "import sys, secrun\n"
        "heavy = ('mujoco', 'pinocchio', 'mink', 'pydantic', 'secrun.spec', 'secrun.fsm', 'secrun.sim')\n"
        "def loaded(): return sorted(m for m in heavy if m in sys.modules)\n"
        "print(' '.join(loaded()) or '-')\n"
        "machine = secrun.compile(secrun.load('put_on'))\n"
        "print(' '.join(loaded()), machine.states[-1])\n"
        "print(secrun.RunResult.__module__, callable(secrun.run), 'mujoco' in sys.modules)\n"
    )
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    bare, compiled, resolved = result.stdout.splitlines()
    assert bare == "-", f"`import secrun` loads {bare}"
    assert compiled == "pydantic secrun.fsm secrun.spec S5", "loading and compiling loads no physics"
    assert resolved == "secrun.runs.action True True"
    assert {"load", "compile", "run", "RunResult"} <= set(dir(secrun))
    with pytest.raises(AttributeError, match="no attribute 'nothing'"):
        secrun.nothing  # noqa: B018


def test_secrun_run_needs_a_scene_for_a_loaded_action() -> None:
    action = secrun.load("put_on")
    with pytest.raises(secrun.SecrunError, match="pass scene="):
        secrun.run(action)


def test_the_readme_example_of_the_python_calls_runs(capsys: pytest.CaptureFixture[str]) -> None:
    readme = (ROOT / "README.md").read_text()
    section = readme[readme.index("## From Python") :]
    block = re.search(r"^```python\n(.*?)^```", section, flags=re.MULTILINE | re.DOTALL)
    assert block is not None
    exec(compile(block.group(1), "README.md", "exec"), {})
    printed = capsys.readouterr().out
    assert printed.startswith("('S1', 'S2', 'S3', 'S4', 'S5') True "), printed
