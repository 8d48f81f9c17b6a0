"""``--viewer``: pause, one tick per right arrow, real time and the text, tested without a display (a window
stands in for MuJoCo's); and with no display, one line, exit 2, before any scene is built."""

from __future__ import annotations

import os
import subprocess
from types import SimpleNamespace

import pytest

from secrun.fsm import Hook, compile_action, execute
from secrun.paths import ACTIONS
from secrun.report.status import RunStatus
from secrun.report.viewer import KEY_RIGHT, KEY_SPACE, Pacing, Viewer, display_problem, overlay_text
from secrun.spec import load_action
from secrun.testing.scripted import ScriptedWorld
from tests.support.cli import SECRUN

PUT_ON = ACTIONS / "put_on.yaml"


def test_without_display_or_wayland_there_is_no_window_on_linux() -> None:
    assert "DISPLAY and WAYLAND_DISPLAY are unset" in (display_problem({}, "linux") or "")
    assert display_problem({"DISPLAY": ":0"}, "linux") is None
    assert display_problem({"WAYLAND_DISPLAY": "wayland-0"}, "linux") is None
    assert display_problem({"DISPLAY": ""}, "linux") is not None


def test_space_pauses_and_resumes_and_the_right_arrow_lets_one_tick_through() -> None:
    pacing = Pacing()
    assert pacing.may_tick()
    pacing.key(KEY_SPACE)
    assert pacing.paused and not pacing.may_tick()
    pacing.key(KEY_RIGHT)
    pacing.key(KEY_RIGHT)
    assert [pacing.may_tick() for _ in range(3)] == [True, True, False]
    pacing.key(KEY_SPACE)
    assert not pacing.paused and pacing.may_tick()


def test_the_right_arrow_pauses_a_running_run() -> None:
    pacing = Pacing()
    pacing.key(KEY_RIGHT)
    assert pacing.paused
    assert [pacing.may_tick() for _ in range(2)] == [True, False]


def test_real_time_waits_for_the_wall_clock_to_catch_up_and_restarts_after_a_pause() -> None:
    now = [100.0]
    pacing = Pacing(clock=lambda: now[0])
    assert pacing.delay(0.0) == 0.0  # the first tick anchors real time
    now[0] += 0.005
    assert pacing.delay(0.02) == pytest.approx(0.015)
    now[0] += 0.5  # slower than real time: no wait
    assert pacing.delay(0.04) == 0.0
    pacing.key(KEY_SPACE)
    assert not pacing.may_tick()
    now[0] += 60.0  # a minute paused
    pacing.key(KEY_SPACE)
    assert pacing.delay(0.06) == 0.0, "after the pause real time starts again from here"
    now[0] += 0.01
    assert pacing.delay(0.08) == pytest.approx(0.01)


def test_the_text_is_the_status_and_what_the_keys_do(machine) -> None:  # noqa: ANN001
    status, pacing = RunStatus(machine), Pacing()
    lines = overlay_text(status, pacing).splitlines()
    assert lines[:-1] == status.lines()
    assert lines[1] == "next S2 expects  T . . N T T"
    assert lines[-1] == "space: pause  right arrow: one tick"
    pacing.key(KEY_SPACE)
    assert overlay_text(status, pacing).splitlines()[-1] == "PAUSED  space: run  right arrow: one tick"
    pacing.ended = True
    assert overlay_text(status, pacing).splitlines()[-1] == "ended: close the window to exit"


class _Window:
    """Stands in for ``mujoco.viewer.Handle``; ``user`` is called at every sync, as a person at the keys."""

    def __init__(self, user) -> None:  # noqa: ANN001
        self.user, self.running, self.texts, self.syncs = user, True, [], 0

    def is_running(self) -> bool:
        return self.running

    def set_texts(self, texts) -> None:  # noqa: ANN001
        self.texts.append(texts[2])

    def sync(self) -> None:
        self.syncs += 1
        self.user(self)

    def close(self) -> None:
        self.running = False


class _Ticks(Hook):
    def __init__(self) -> None:
        self.count = 0

    def after_tick(self) -> None:
        self.count += 1


def _viewer(machine, user) -> tuple[Viewer, _Window]:  # noqa: ANN001
    window = _Window(user)
    viewer = Viewer(
        SimpleNamespace(model=None, data=None), machine, realtime=False, open_window=lambda m, d, key: window
    )
    return viewer, window


def test_a_paused_run_takes_one_tick_per_right_arrow_then_runs_on(machine) -> None:  # noqa: ANN001
    ticks = _Ticks()
    pressed: list[int] = []  # the tick count at each right arrow

    def user(window: _Window) -> None:
        if viewer.pacing.paused and len(pressed) < 3:
            pressed.append(ticks.count)
            viewer.pacing.key(KEY_RIGHT)
        elif viewer.pacing.paused:
            viewer.pacing.key(KEY_SPACE)  # enough stepping: run on
        if viewer.pacing.ended:
            window.close()

    viewer, window = _viewer(machine, user)
    viewer.pacing.key(KEY_SPACE)  # paused from the start
    outcome = execute(machine, ScriptedWorld.nominal(machine), hooks=[ticks, viewer])
    viewer.close()
    assert outcome.success
    assert pressed == [0, 1, 2], "each right arrow let exactly one tick through"
    assert ticks.count > 3 and not viewer.pacing.paused
    assert window.texts[-1].splitlines()[1] == "success"
    assert window.texts[-1].splitlines()[-1] == "ended: close the window to exit"


def test_the_window_stays_open_on_the_end_until_it_is_closed(machine) -> None:  # noqa: ANN001
    after_end: list[int] = []

    def user(window: _Window) -> None:
        if viewer.pacing.ended:
            after_end.append(window.syncs)
            if len(after_end) == 5:
                window.close()

    viewer, window = _viewer(machine, user)
    assert execute(machine, ScriptedWorld.nominal(machine), hooks=[viewer]).success
    viewer.close()
    assert len(after_end) == 5 and not window.running


def test_a_window_closed_during_the_run_lets_it_go_on_to_its_end(machine) -> None:  # noqa: ANN001
    def user(window: _Window) -> None:
        window.close()

    viewer, window = _viewer(machine, user)
    viewer.pacing.key(KEY_SPACE)  # paused: only a closed window lets it on
    assert execute(machine, ScriptedWorld.nominal(machine), hooks=[viewer]).success
    viewer.close()
    assert window.syncs == 1


def _no_display() -> dict[str, str]:
    return {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY")}


def _secrun(*args: str, env: dict[str, str]) -> subprocess.CompletedProcess[str]:
    return subprocess.run([SECRUN, *args], capture_output=True, text=True, timeout=300, check=False, env=env)


def test_without_a_display_it_is_one_line_and_nothing_runs() -> None:
    done = _secrun(str(PUT_ON), "--scene", "--viewer", env=_no_display())
    assert done.returncode == 2
    assert done.stderr.splitlines() == [
        "secrun: error: --viewer: no display to show it on (DISPLAY and WAYLAND_DISPLAY are unset); "
        "--record out.mp4 films it"
    ]
    assert done.stdout == ""


def test_a_display_that_does_not_answer_is_one_line_too() -> None:
    done = _secrun(str(PUT_ON), "--scene", "--viewer", env={**_no_display(), "DISPLAY": ":4711"})
    assert done.returncode == 2
    assert done.stderr.splitlines() == [
        "secrun: cannot open the viewer: GLFW cannot start (no usable display)"
    ]
    assert done.stdout == "", "the run did not start"


def test_the_window_follows_a_task_from_step_to_step(machine) -> None:  # noqa: ANN001
    # A task's steps share one window: each step's text is its own machine's, and the pacing goes on from
    # the sim time the steps before took (not from 0 again, which would race through the next step).
    def user(window: _Window) -> None:
        if viewer.pacing.ended and viewer.status.machine is second:
            window.close()

    second = compile_action(load_action(ACTIONS / "take_down.yaml"))
    viewer, window = _viewer(machine, user)
    first = execute(machine, ScriptedWorld.nominal(machine), hooks=[viewer])
    assert viewer.pacing.ended
    follow = viewer.follow(SimpleNamespace(model=None, data=None), second)
    assert follow is viewer and not viewer.pacing.ended, "the next step runs"
    assert viewer._earlier == pytest.approx(first.time, abs=0.05)
    assert execute(second, ScriptedWorld.nominal(second), hooks=[viewer]).success
    viewer.close()
    assert "take_down" in window.texts[-1] and not window.running
