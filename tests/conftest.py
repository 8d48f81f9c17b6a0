"""Fixtures shared by every test folder; a folder's own conftest.py holds those only its tests share.

Plain helpers (the fixtures on disk, the console script, copies of shipped files) are in tests/support/.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from tests.support.traces import ShippedTrace, traced_run


@pytest.fixture(scope="session")
def shipped_trace(tmp_path_factory: pytest.TempPathFactory) -> ShippedTrace:
    """The trace of a successful run of a shipped action in its default scene, nominal or in the variant
    of a seed: ``shipped_trace("put_on")``, ``shipped_trace("cut", 3)``. Each is run once a session (a
    worker's, under xdist), whichever tests ask for it; a run that fails fails the test that asked for it.
    Read them; copy one to change it."""
    folder = tmp_path_factory.mktemp("shipped_traces")
    made: dict[tuple[str, int | None], Path] = {}

    def trace(name: str, seed: int | None = None) -> Path:
        if (name, seed) not in made:
            where = folder / ("nominal" if seed is None else f"seed_{seed}")
            where.mkdir(exist_ok=True)
            made[name, seed] = traced_run(name, where, seed)
        return made[name, seed]

    return trace
