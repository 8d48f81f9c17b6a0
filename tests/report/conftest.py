"""Fixtures the report tests share."""

from __future__ import annotations

import pytest

from secrun.fsm import Machine, compile_action
from secrun.paths import ACTIONS
from secrun.spec import load_action


@pytest.fixture(scope="module")
def machine() -> Machine:
    """put_on's machine, compiled from its file (the recorder and the viewer draw it)."""
    put_on = ACTIONS / "put_on.yaml"
    return compile_action(load_action(put_on), source=put_on)
