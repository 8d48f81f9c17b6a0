"""Watching a run (``--viewer``): MuJoCo's passive viewer, stepped by the run loop's hooks.

:class:`Viewer` is a hook. Before each control tick it waits while the run is paused (space pauses and
resumes; the right arrow pauses and lets exactly one control tick through), and after each tick it shows
the new state of the world, paced to real time, with :class:`RunStatus`'s lines in the top left corner.
When the run ends the window stays open on its last state until it is closed. Closing the window earlier
lets the run go on to its end, headless.

What needs no display is apart and tested without one: :class:`Pacing` (pause, step, real time) and
:func:`overlay_text`. :func:`display_problem` says why no window can open here (no ``DISPLAY`` and no
``WAYLAND_DISPLAY``), before anything is built.
"""

from __future__ import annotations

import os
import queue
import sys
import threading
import time
from collections.abc import Callable, Mapping
from typing import TYPE_CHECKING, Any

from secrun.exceptions import SecrunError
from secrun.fsm import Event, Execution, Hook, Machine, Outcome
from secrun.report.status import RunStatus

# MuJoCo and GLFW are imported only when a window opens: the command line checks display_problem first.

if TYPE_CHECKING:
    from secrun.sim.world import MujocoWorld

__all__ = ("KEY_RIGHT", "KEY_SPACE", "Pacing", "Viewer", "ViewerError", "display_problem", "overlay_text")

#: GLFW's key codes, which the viewer's key callback gets.
KEY_SPACE, KEY_RIGHT = 32, 262
#: How long the viewer may take to open its window before it counts as failed [s].
OPEN_TIMEOUT = 30.0
#: How often a paused run (or a finished one) refreshes the window [s].
IDLE = 1 / 60


class ViewerError(SecrunError):
    """The viewer cannot open (no display, a window system that refuses it)."""


def display_problem(environ: Mapping[str, str] | None = None, platform: str = sys.platform) -> str | None:
    """Why no viewer window can open here, or None when it may."""
    environ = os.environ if environ is None else environ
    if platform.startswith("linux") and not (environ.get("DISPLAY") or environ.get("WAYLAND_DISPLAY")):
        return "no display to show it on (DISPLAY and WAYLAND_DISPLAY are unset); --record out.mp4 films it"
    return None


class Pacing:
    """Pause, single steps and real time, as the keys set them (thread-safe: keys come from the viewer's
    thread, ticks from the run's).

    Attributes:
        paused: True while the run waits. ended: the run is over (the text says so).
    """

    def __init__(self, clock: Callable[[], float] = time.monotonic) -> None:
        self._clock = clock
        self._lock = threading.Lock()
        self.paused = False
        self.ended = False
        self._steps = 0
        self._origin: tuple[float, float] | None = None  # (wall, sim) when real time was last re-anchored

    def key(self, keycode: int) -> None:
        """The viewer's key callback: space pauses and resumes, the right arrow pauses and steps one tick."""
        with self._lock:
            if keycode == KEY_SPACE:
                self.paused = not self.paused
                self._steps = 0
            elif keycode == KEY_RIGHT:
                self.paused = True
                self._steps += 1

    def may_tick(self) -> bool:
        """Whether the run may take its next tick now (a step granted by the right arrow is used up)."""
        with self._lock:
            if not self.paused:
                return True
            if self._steps:
                self._steps -= 1
                self._origin = None  # after a pause, real time starts again from here
                return True
            self._origin = None
            return False

    def delay(self, sim_time: float) -> float:
        """Wall seconds to wait so that ``sim_time`` [s] is shown no sooner than in real time."""
        now = self._clock()
        with self._lock:
            if self._origin is None or self.paused:
                self._origin = (now, sim_time)
                return 0.0
            wall0, sim0 = self._origin
        return max(0.0, (sim_time - sim0) - (now - wall0))


def overlay_text(status: RunStatus, pacing: Pacing) -> str:
    """What the viewer writes in its top left corner: the status, then what the keys do now."""
    if pacing.ended:
        hint = "ended: close the window to exit"
    elif pacing.paused:
        hint = "PAUSED  space: run  right arrow: one tick"
    else:
        hint = "space: pause  right arrow: one tick"
    return "\n".join([*status.lines(), hint])


class Viewer(Hook):
    """Shows a run in MuJoCo's passive viewer; call :meth:`close` after the run (it waits for the window
    to be closed)."""

    def __init__(
        self,
        world: MujocoWorld,
        machine: Machine,
        *,
        realtime: bool = True,
        open_window: Callable[[Any, Any, Callable[[int], None]], Any] | None = None,
    ) -> None:
        """Opens the window on ``world``'s model and data.

        Args:
            world: the settled :class:`secrun.sim.world.MujocoWorld` the run steps.
            machine: the machine that runs (for the text).
            realtime: pace the run to wall-clock time (else as fast as it runs).
            open_window: ``(model, data, key_callback) -> handle`` (default: MuJoCo's passive viewer); the
                handle is used as ``mujoco.viewer.Handle`` is (``is_running``, ``set_texts``, ``sync``,
                ``close``).

        Raises:
            ViewerError: no display, or the window did not open.
        """
        self.world, self.realtime = world, realtime
        self.status = RunStatus(machine)
        self.pacing = Pacing()
        self._earlier = 0.0  # sim time of the steps before this one, in a task [s]
        self._handle = (open_window or _open)(world.model, world.data, self.pacing.key)

    def follow(self, world: MujocoWorld, machine: Machine) -> Viewer:
        """The viewer of the next step of a task, in ``world`` (the same model and data, its roles bound
        anew) running ``machine``: the same window, paced on from where the step before ended."""
        self._earlier += self.status.time
        self.world, self.status = world, RunStatus(machine)
        self.pacing.ended = False
        return self

    def on_start(self, execution: Execution) -> None:
        self.status.on_start(execution)
        self._show()

    def on_state(self, index: int, name: str, attempt: int) -> None:
        self.status.on_state(index, name, attempt)

    def on_event(self, event: Event) -> None:
        self.status.on_event(event)

    def before_tick(self) -> None:
        while self._handle.is_running() and not self.pacing.may_tick():
            self._show()
            time.sleep(IDLE)

    def after_tick(self) -> None:
        self.status.after_tick()
        if self.realtime and self._handle.is_running():
            time.sleep(self.pacing.delay(self._earlier + self.status.time))
        self._show()

    def on_end(self, outcome: Outcome) -> None:
        self.pacing.ended = True
        self._show()

    def _show(self) -> None:
        handle = self._handle
        if handle.is_running():
            # (font, grid position, left column, right column): None is the viewer's default font, top left.
            handle.set_texts((None, None, overlay_text(self.status, self.pacing), ""))
            handle.sync()

    def close(self) -> None:
        """Waits until the window is closed, then frees it."""
        try:
            while self._handle.is_running():
                self._show()
                time.sleep(IDLE)
        finally:
            self._handle.close()


def _open(model: Any, data: Any, key: Callable[[int], None]) -> Any:
    """``mujoco.viewer.launch_passive`` that fails rather than hangs: its window thread raises where the
    caller never sees it, and the caller would wait for the handle forever."""
    problem = display_problem()
    if problem:
        raise ViewerError(f"cannot open the viewer: {problem}")
    import glfw
    import mujoco.viewer

    if not glfw.init():
        raise ViewerError("cannot open the viewer: GLFW cannot start (no usable display)")
    handles: queue.Queue[Any] = queue.Queue(1)
    errors: queue.Queue[BaseException] = queue.Queue(1)

    def launch() -> None:
        try:
            handles.put(mujoco.viewer.launch_passive(model, data, key_callback=key))
        except Exception as err:  # whatever the window system says; reported below as one line
            errors.put(err)

    threading.Thread(target=launch, daemon=True).start()
    deadline = time.monotonic() + OPEN_TIMEOUT
    while time.monotonic() < deadline:
        if not errors.empty():
            raise ViewerError(f"cannot open the viewer: {' '.join(str(errors.get()).split())}")
        try:
            return handles.get(timeout=0.1)
        except queue.Empty:
            continue
    raise ViewerError(f"cannot open the viewer: no window after {OPEN_TIMEOUT:.0f} s")
