"""What every command that runs offers, the same way: ``--trace``, ``--seed``, ``--robot``, ``--retry``,
``--inject``, ``--viewer``, ``--record`` (``--fps``, ``--size``), their checks before anything is built, and
the hooks they become once the world has settled (:class:`Outputs`), for a single action (one step) and a
task (each step, one trace, one film, one window).
"""

from __future__ import annotations

import argparse
from collections.abc import Mapping
from pathlib import Path
from typing import TYPE_CHECKING, Any

from secrun.cli import options
from secrun.report.output import output_problem

if TYPE_CHECKING:
    from secrun.fsm import Hook, Machine
    from secrun.report.video import Recorder
    from secrun.report.viewer import Viewer
    from secrun.sim.world import MujocoWorld

#: The options that only a run takes (an action without ``--scene`` only shows its machine).
RUN_OPTIONS = ("trace", "seed", "retry", "inject", "viewer", "record", "fps", "size", "robot")
#: The options that only a recording takes.
RECORD_OPTIONS = ("fps", "size")
_RECORD_SUFFIXES = (".mp4", ".gif")


def add_arguments(
    parser: argparse.ArgumentParser, *, what: str, inject_metavar: str, inject_example: str
) -> None:
    """The run options; ``what``: "run" or "task"; ``inject_metavar``, ``inject_example``: how a fault is
    written there."""
    parser.add_argument("--trace", metavar="OUT.jsonl", help=f"write the {what}'s events as JSON lines")
    options.add_scene_seed(parser)
    options.add_robot(parser)
    options.add_retry(parser)
    parser.add_argument(
        "--viewer",
        action="store_true",
        help=f"watch the {what} in MuJoCo's viewer, in real time (space pauses, the right arrow steps one "
        "control tick); needs a display",
    )
    parser.add_argument(
        "--record",
        metavar="OUT.mp4|gif",
        help=f"record a video of the {what} from the scene's camera, offscreen (EGL, else OSMesa), with the "
        "state and the relations written over it",
    )
    parser.add_argument(
        "--fps",
        type=options.fps,
        default=None,
        help=f"frames per second of sim time of --record, {options.FPS_RANGE[0]} to {options.FPS_RANGE[1]} "
        f"(the control rate; default {options.DEFAULT_FPS})",
    )
    parser.add_argument(
        "--size",
        type=options.size,
        default=None,
        metavar="WxH",
        help=f"frame size of --record in pixels, even numbers, width {options.WIDTH_RANGE[0]} to "
        f"{options.WIDTH_RANGE[1]}, height {options.HEIGHT_RANGE[0]} to {options.HEIGHT_RANGE[1]} "
        f"(default {options.DEFAULT_SIZE[0]}x{options.DEFAULT_SIZE[1]})",
    )
    parser.add_argument(
        "--inject",
        action="append",
        default=[],
        metavar=inject_metavar,
        help=f"inject a fault, e.g. {inject_example} (repeatable; `secrun inject --list` lists them)",
    )


def problem(args: argparse.Namespace, inputs: Mapping[str, str | Path]) -> str | None:
    """Why the outputs asked for cannot be had (a usage error, before anything is built), or None; then
    MuJoCo's OpenGL backend is chosen for a recording (MuJoCo takes it when it is imported, which it is not
    yet: :mod:`secrun.report.gl`).

    Args:
        args: the parsed options. inputs: what the run reads, by what it is ("the scene file": path), that
            no output may overwrite.
    """
    unrecorded = [f"--{name}" for name in RECORD_OPTIONS if getattr(args, name) is not None]
    if unrecorded and not args.record:
        verb = "applies" if len(unrecorded) == 1 else "apply"
        return f"{', '.join(unrecorded)} {verb} only to a recording: add --record OUT.mp4|gif"
    if args.record and Path(args.record).suffix.lower() not in _RECORD_SUFFIXES:
        return f"--record {args.record}: the video must end in .mp4 or .gif"
    if args.viewer and args.record:
        # Untried together: the viewer's window and the offscreen renderer each make an OpenGL context.
        return "--viewer and --record: use one at a time"
    if args.viewer:
        from secrun.report.viewer import display_problem

        shown = display_problem()
        if shown:
            return f"--viewer: {shown}"
    # The trace is checked with the other arguments, before any scene is built.
    cannot = args.trace and output_problem(args.trace, dict(inputs))
    if cannot:
        return f"cannot write the trace {args.trace}: {cannot}"
    if args.record:
        if args.trace and Path(args.record).resolve() == Path(args.trace).resolve():
            return f"cannot write the video {args.record}: it is also the trace"
        cannot = output_problem(args.record, dict(inputs))
        if cannot:
            return f"cannot write the video {args.record}: {cannot}"
        from secrun.report.gl import choose_backend

        choose_backend()
    return None


class Outputs:
    """The video and the viewer a run asked for, made once the world has settled and handed on from step
    to step (:meth:`hooks`); :meth:`close` after the run finishes the film and waits for the window."""

    def __init__(self, args: argparse.Namespace) -> None:
        self.args = args
        self.recorder: Recorder | None = None
        self.viewer: Viewer | None = None

    def hooks(self, world: MujocoWorld, machine: Machine) -> list[Hook]:
        """The hooks of a step (the first makes the recorder and opens the window)."""
        args, hooks = self.args, []
        if args.record:
            if self.recorder is None:
                # Imported only to record, so that a run without a video never loads imageio.
                from secrun.report.video import Recorder

                fps = args.fps or options.DEFAULT_FPS
                size = args.size or options.DEFAULT_SIZE
                self.recorder = Recorder(world, args.record, machine, fps=fps, size=size)
                hooks.append(self.recorder)
            else:
                hooks.append(self.recorder.follow(world, machine))
        if args.viewer:
            if self.viewer is None:
                from secrun.report.viewer import Viewer

                self.viewer = Viewer(world, machine)
                hooks.append(self.viewer)
            else:
                hooks.append(self.viewer.follow(world, machine))
        return hooks

    def step_hooks(self, index: int, world: MujocoWorld, machine: Machine) -> list[Hook]:
        """:meth:`hooks` as a task's ``on_step``."""
        return self.hooks(world, machine)

    def finish(self) -> None:
        """Finishes the film (after the run, or when it raised)."""
        if self.recorder is not None:
            self.recorder.close()

    def close_viewer(self) -> None:
        """Waits for the window to be closed (it stays on the run's end)."""
        if self.viewer is not None:
            self.viewer.close()


def why_failed(failure: Any) -> str:
    """``(kind): the sentence`` on one line, for the one line on stderr that says a run or a task failed
    (a script that reads only stderr learns why); ``before its last state`` when it ended unfinished."""
    if failure is None:
        return "before its last state"
    return f"({failure.kind.value}): {' '.join(failure.sentence.split())}"


def given_run_options(args: Any) -> list[str]:
    """The run options given on the command line, as written (``--trace``)."""
    return [f"--{name}" for name in RUN_OPTIONS if getattr(args, name) not in (None, False, [])]


__all__ = ("RECORD_OPTIONS", "RUN_OPTIONS", "Outputs", "add_arguments", "given_run_options", "problem")
