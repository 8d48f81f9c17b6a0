"""The one live view (secrun.report.live.LiveView) of a single action and of a task: a step's heading and
report only when the work has several steps."""

from __future__ import annotations

from types import SimpleNamespace

import pytest
from rich.console import Console

from secrun.fsm import compile_action
from secrun.paths import ACTIONS
from secrun.report.live import LiveView
from secrun.spec import Role, load_action


@pytest.mark.parametrize(("steps", "several"), [(1, False), (3, True)])
def test_a_step_heading_only_when_the_work_has_several_steps(steps: int, several: bool) -> None:
    machine = compile_action(load_action(ACTIONS / "put_on.yaml"))
    world = SimpleNamespace(built=SimpleNamespace(objects={Role.TOOL: SimpleNamespace(name="hand")}))
    console = Console(record=True, width=200)
    live = LiveView(console=console, steps=steps)
    hooks = live.step_hooks(0, world, machine)  # type: ignore[arg-type]
    out = console.export_text()
    assert (f"step 1/{steps}: put_on (tool=hand)" in out) is several
    # The step's machine names the sensors of its transitions; a step of several ends with its report.
    assert live.machine is machine and len(hooks) == (2 if several else 1)
