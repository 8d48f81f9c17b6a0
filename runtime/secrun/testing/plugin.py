"""The pytest plugin (entry point ``secrun``): fixtures for failure-injection tests of your own actions.

Installed with secrun, pytest loads it by itself. Fixtures:

- ``secrun_run``: runs an action in MuJoCo, as :func:`secrun.testing.run_action` does, with its trace
  written into the test's temporary folder; paths are taken from the folder pytest runs in (its
  rootdir), so ``secrun_run("actions/put_on.yaml", inject=["knock@S3:role=obj2"])`` works from the root.
- ``secrun_machine``: compiles an action file into its machine (for scripted tests without physics).
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from pathlib import Path

import pytest

from secrun.fsm import Machine, compile_file
from secrun.testing.runs import ActionRun, run_action


@pytest.fixture
def secrun_run(request: pytest.FixtureRequest, tmp_path: Path) -> Callable[..., ActionRun]:
    """``secrun_run(action, scene=None, *, inject=(), seed=None, retry=None) -> ActionRun``."""
    root = Path(request.config.rootpath)
    runs = 0

    def run(
        action: str | Path,
        scene: str | Path | None = None,
        *,
        inject: Sequence[str] = (),
        seed: int | None = None,
        retry: int | None = None,
    ) -> ActionRun:
        nonlocal runs
        runs += 1
        path = Path(action) if Path(action).is_absolute() else root / action
        where = None if scene is None else (Path(scene) if Path(scene).is_absolute() else root / scene)
        trace = tmp_path / f"{path.stem}-{runs}.jsonl"
        return run_action(path, where, inject=inject, seed=seed, retry=retry, trace=trace)

    return run


@pytest.fixture
def secrun_machine(request: pytest.FixtureRequest) -> Callable[[str | Path], Machine]:
    """``secrun_machine(action) -> Machine``: an action file compiled (paths from the rootdir)."""
    root = Path(request.config.rootpath)

    def machine(action: str | Path) -> Machine:
        return compile_file(Path(action) if Path(action).is_absolute() else root / action)

    return machine


__all__ = ("secrun_machine", "secrun_run")
