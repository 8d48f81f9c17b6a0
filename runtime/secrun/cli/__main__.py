"""The ``secrun`` console script (and ``python -m secrun``, ``python -m secrun.cli``): the process around
:func:`secrun.cli.main`.

What holds for every command is settled here, before a command (and with it MuJoCo) is imported:

- SIGINT and SIGTERM end the process at once, whatever it is doing (importing, building a scene, running),
  with ``secrun: interrupted`` on stderr and exit 130 or 143. Nothing is unwound, so nothing can print a
  traceback or "Exception ignored"; a trace on disk ends on its last whole line (it is written a line at a
  time), and the processes it started (workers, a library's helpers) are ended too.
- A reader that goes away (``secrun lint actions/ | head -1``) is no failure: what is left to print goes
  nowhere, and the exit status is the command's.
- Standard output that cannot be written (onto a full disk) is one line on stderr and exit 2.
- Python warnings (a library's deprecation, numpy's floating-point RuntimeWarning) are not shown: what
  secrun has to say is its own located lines, and a physics value gone bad is caught as an error where it
  arises (``cannot-build``, ``mujoco-warning``). The test suite turns every warning into an error, so none
  goes unnoticed there; ``python -W default -m secrun.cli`` (or ``PYTHONWARNINGS``) shows them again.
"""

from __future__ import annotations

import contextlib
import os
import signal
import sys
import warnings
from pathlib import Path
from types import FrameType
from typing import Any, NoReturn, TextIO

from secrun.exceptions import SecrunError

#: The exit status of a run ended by a signal: 128 + its number, as a shell reports it.
SIGNAL_EXITS = {signum: 128 + signum for signum in (signal.SIGINT, signal.SIGTERM)}

_stopping = False


def _interrupted(signum: int, frame: FrameType | None) -> None:
    """Ends the process now: its children are ended, what is printed so far is flushed, one line."""
    global _stopping
    if not _stopping:  # a second signal while the first is handled (a flush that blocks) ends at once
        _stopping = True
        _end_children()
        with contextlib.suppress(Exception):  # a flush interrupted mid-write cannot be re-entered
            sys.stdout.flush()
    with contextlib.suppress(OSError):
        if os.isatty(2):
            os.write(2, b"\x1b[?25h")  # a progress bar hides the cursor; give it back
        os.write(2, b"secrun: interrupted\n")
    os._exit(SIGNAL_EXITS[signum])


def _end_children() -> None:
    """Ends the processes this one started, deepest first: a library's helper (glfw probes its library in
    a child that reads stdin), ``secrun inject --jobs``'s workers and theirs. Left alone they outlive it,
    and print tracebacks of their own as the pipes to it close."""
    for pid in reversed(_descendants(os.getpid())):
        with contextlib.suppress(OSError):
            os.kill(pid, signal.SIGTERM)
    multiprocessing = sys.modules.get("multiprocessing")
    if multiprocessing is None:
        return
    with contextlib.suppress(Exception):
        for child in multiprocessing.active_children():  # the workers, where /proc does not list them
            child.terminate()
        # What multiprocessing runs at exit: frees the workers' semaphores, else its resource tracker
        # warns of them once this process is gone.
        multiprocessing.util._run_finalizers(0)


def _descendants(pid: int) -> list[int]:
    """``pid``'s children, then theirs (as Linux lists them in /proc; elsewhere none)."""
    try:
        tasks = os.listdir(f"/proc/{pid}/task")
        children = [
            int(child)
            for task in tasks
            for child in Path(f"/proc/{pid}/task/{task}/children").read_text().split()
        ]
    except OSError:
        return []
    return children + [d for child in children for d in _descendants(child)]


class OutputError(SecrunError):
    """Standard output cannot be written (a full disk, an I/O error)."""


class _Stream:
    """A standard stream whose reader may go away: then what is written goes nowhere, and nothing fails.

    Any other write error on stdout is raised once as :class:`OutputError`; on stderr, where it could not
    be reported, it is dropped the same way.
    """

    def __init__(self, stream: TextIO, name: str, report: bool) -> None:
        self._stream = stream
        self._name = name
        self._report = report

    def write(self, text: str) -> int:
        try:
            return self._stream.write(text)
        except OSError as err:
            self._lost(err)
            return len(text)

    def flush(self) -> None:
        try:
            self._stream.flush()
        except OSError as err:
            self._lost(err)

    def _lost(self, err: OSError) -> None:
        # The descriptor now points at devnull: what is still buffered, and the interpreter's last flush,
        # go there rather than failing again.
        devnull = os.open(os.devnull, os.O_WRONLY)
        try:
            os.dup2(devnull, self._stream.fileno())
        finally:
            os.close(devnull)
        with contextlib.suppress(OSError):
            self._stream.flush()
        if self._report and not isinstance(err, BrokenPipeError):
            self._report = False
            raise OutputError(f"cannot write to {self._name}: {err.strerror or err}") from err

    def __getattr__(self, name: str) -> Any:
        return getattr(self._stream, name)


def _fill_closed_descriptors() -> None:
    """A standard descriptor closed by the caller (``secrun ... >&-``) becomes devnull, so that no file
    opened later (a trace) takes its number and gets what C code prints."""
    for fd in (0, 1, 2):
        try:
            os.fstat(fd)
        except OSError:
            os.open(os.devnull, os.O_RDWR)  # the lowest free number, which is this one


def quiet_warnings() -> None:
    """No Python warning reaches the user, unless asked for with ``-W`` or ``PYTHONWARNINGS``."""
    if not sys.warnoptions:
        warnings.simplefilter("ignore")


def main() -> NoReturn:
    """Runs ``secrun`` with this process's arguments and exits with its status."""
    for signum in SIGNAL_EXITS:
        signal.signal(signum, _interrupted)
    _fill_closed_descriptors()
    quiet_warnings()
    # Python leaves a stream that was closed at start-up as None, and print() then writes nowhere.
    if sys.stdout is not None:
        sys.stdout = _Stream(sys.stdout, "stdout", report=True)  # type: ignore[assignment]
    if sys.stderr is not None:
        sys.stderr = _Stream(sys.stderr, "stderr", report=False)  # type: ignore[assignment]
    from secrun.cli import main as secrun

    code = secrun()
    try:
        if sys.stdout is not None:
            sys.stdout.flush()
    except OutputError as err:
        print(f"secrun: {err}", file=sys.stderr)
        code = 2
    # The command is done and has said so: a signal now would meet the interpreter's teardown, which puts
    # back the default handlers (killed, no line), so it is ignored, and the status stays the command's.
    for signum in SIGNAL_EXITS:
        signal.signal(signum, signal.SIG_IGN)
    sys.exit(code)


if __name__ == "__main__":
    main()
