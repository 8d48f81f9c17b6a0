"""Traces of runs of the shipped actions, as the ``shipped_trace`` fixture (tests/conftest.py) keeps them."""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

from secrun.paths import ACTIONS
from secrun.testing import run_action

#: ``shipped_trace(name, seed=None)``: the trace of a successful run of a shipped action.
ShippedTrace = Callable[..., Path]


def traced_run(name: str, folder: Path, seed: int | None = None) -> Path:
    """Runs the shipped action ``name`` in its default scene (the variant of ``seed``, if given) with its
    trace as ``folder/NAME.jsonl``, and returns that path; the run must succeed."""
    path = folder / f"{name}.jsonl"
    run = run_action(ACTIONS / f"{name}.yaml", trace=path, seed=seed)
    assert run.outcome.success, run.failure
    return path
