"""The pytest plugin (entry point ``secrun``): fixtures for failure-injection tests of your own actions.

Installed with secrun, pytest loads it by itself. Fixtures:

- ``secrun_run``: runs an action in MuJoCo, as :func:`secrun.testing.run_action` does, with its trace
  written into the test's temporary folder: ``secrun_run("put_on", inject=["knock@S3:role=obj2"])``.
- ``secrun_machine``: compiles an action into its machine (for scripted tests without physics).

Both take a shipped action by name (``"put_on"``, as ``secrun put_on`` and ``secrun.load`` take it) or a
path: absolute, or relative to the folder of the test file (``"my_action.yaml"`` beside it), never to
pytest's rootdir or the working folder (:mod:`secrun.testing.locate`). The plugin also tells
:func:`~secrun.testing.run_action` which test is running, so that it takes relative paths the same way.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator, Sequence
from pathlib import Path

import pytest

from secrun.api import compile as compile_machine
from secrun.exceptions import SecrunError
from secrun.fsm import Machine
from secrun.testing.locate import RunningTest, find_action, find_scene, inside_test
from secrun.testing.runs import ActionRun, run_action


# The old-style wrapper: pytest 7 (pluggy 1.0) loads this plugin too, wherever secrun is installed.
@pytest.hookimpl(hookwrapper=True)
def pytest_runtest_protocol(item: pytest.Item) -> Iterator[None]:
    """Marks the item's file as the test being run, for the paths :func:`run_action` is given."""
    with inside_test(item.path, item.config.rootpath):
        yield


def _test_of(request: pytest.FixtureRequest) -> RunningTest:
    return RunningTest(Path(request.path).resolve(), Path(request.config.rootpath).resolve())


@pytest.fixture
def secrun_run(request: pytest.FixtureRequest, tmp_path: Path) -> Callable[..., ActionRun]:
    """``secrun_run(action, scene=None, *, inject=(), seed=None, retry=None) -> ActionRun``.

    ``action`` is a shipped action's name or a path from the test file's folder; ``scene`` a path taken
    the same way (None: the action's own scene). The trace is ``<tmp_path>/<action>-<n>.jsonl``.
    """
    test = _test_of(request)
    runs = 0

    def run(
        action: str | Path,
        scene: str | Path | None = None,
        *,
        inject: Sequence[str] = (),
        seed: int | None = None,
        retry: int | None = None,
    ) -> ActionRun:
        __tracebackhide__ = True
        nonlocal runs
        runs += 1
        path = find_action(action, test)
        where = find_scene(scene, path, test)
        trace = tmp_path / f"{path.stem}-{runs}.jsonl"
        return run_action(path, where, inject=inject, seed=seed, retry=retry, trace=trace)

    return run


@pytest.fixture
def secrun_machine(request: pytest.FixtureRequest) -> Callable[[str | Path], Machine]:
    """``secrun_machine(action) -> Machine``: a shipped action or an action file (from the test file's
    folder) loaded, linted and compiled, as :func:`secrun.compile` does."""
    test = _test_of(request)

    def machine(action: str | Path) -> Machine:
        __tracebackhide__ = True
        try:
            return compile_machine(find_action(action, test))
        except SecrunError as error:
            # A bad file is said in its located message: the test's line is the place, not secrun's.
            raise error.with_traceback(None) from error.__cause__

    return machine


__all__ = ("secrun_machine", "secrun_run")
