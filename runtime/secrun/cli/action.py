"""Show an action's machine, or run it in MuJoCo.

    secrun ACTION.yaml                   validate, compile and print the machine
    secrun ACTION.yaml --scene [SCENE]   run it headless; no value: the action's default scene,
                                         scenes/<stem>.yaml beside the action file
    secrun put_on [--scene]              a shipped action, by name (`secrun init DIR` copies them out)
        --inject knock@S3:role=obj2      with a fault (repeatable; see `secrun inject --list`)

Every error of the action file is printed, one located line each (exit 2); its lint warnings are printed
and the action goes on.

Exit 0 success, 1 the action failed (when run), 2 bad input or usage.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from secrun.cli import COMMANDS, options
from secrun.exceptions import finding_lines
from secrun.fsm import compile_action
from secrun.paths import action_file, default_scene_path, shipped_actions
from secrun.report.output import output_problem
from secrun.report.terminal import print_machine
from secrun.sec.lint import library_warnings
from secrun.spec import check_action_file

#: ``--scene`` given without a value: use the action's default scene.
DEFAULT_SCENE = "<default>"
#: Options that only mean something when the action runs, as the error names them.
RUN_OPTIONS = ("trace", "seed", "retry", "inject", "viewer", "record", "fps", "size", "robot")
#: Options that only mean something with ``--record``.
RECORD_OPTIONS = ("fps", "size")
_RECORD_SUFFIXES = (".mp4", ".gif")


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument(
        "action", metavar="ACTION.yaml", help="the action file, or the name of a shipped action (put_on)"
    )
    parser.add_argument(
        "--scene",
        nargs="?",
        const=DEFAULT_SCENE,
        default=None,
        metavar="SCENE",
        help="run in MuJoCo in this scene (no value: scenes/<action stem>.yaml beside the action)",
    )
    parser.add_argument("--trace", metavar="OUT.jsonl", help="write the run's events as JSON lines")
    options.add_scene_seed(parser)
    options.add_robot(parser)
    parser.add_argument(
        "--retry",
        type=options.retry,
        default=None,
        help=f"re-runs of a state after a postcondition failure, {options.RETRY_RANGE[0]} to "
        f"{options.RETRY_RANGE[1]} (default: the action's own)",
    )
    parser.add_argument(
        "--viewer",
        action="store_true",
        help="watch the run in MuJoCo's viewer, in real time (space pauses, the right arrow steps one "
        "control tick); needs a display",
    )
    parser.add_argument(
        "--record",
        metavar="OUT.mp4|gif",
        help="record a video of the run from the scene's camera, offscreen (EGL, else OSMesa), with the "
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
        metavar="FAULT[@STATE][:k=v,...]",
        help="inject a fault, e.g. knock@S3:role=obj2 (repeatable; `secrun inject --list` lists them)",
    )


def _usage_error(message: str) -> int:
    print(f"secrun: error: {message}", file=sys.stderr)
    return 2


def run(args: argparse.Namespace) -> int:
    path = action_file(args.action)
    if not path.is_file():
        return _usage_error(f"{path}: no such action file{_or_command(args.action)}")
    checked = check_action_file(path)
    warnings = sorted((*checked.warnings, *library_warnings(path)), key=lambda e: (e.line, e.col, e.code))
    for line in finding_lines(warnings):
        print(f"secrun: {line}", file=sys.stderr)
    machine = compile_action(checked.action, source=path)
    if args.scene is None:
        given = [f"--{name}" for name in RUN_OPTIONS if getattr(args, name) not in (None, False, [])]
        if given:
            verb = "applies" if len(given) == 1 else "apply"
            return _usage_error(f"{', '.join(given)} {verb} only to a run: add --scene [SCENE]")
        print_machine(machine)
        return 0
    unrecorded = [f"--{name}" for name in RECORD_OPTIONS if getattr(args, name) is not None]
    if unrecorded and not args.record:
        verb = "applies" if len(unrecorded) == 1 else "apply"
        return _usage_error(f"{', '.join(unrecorded)} {verb} only to a recording: add --record OUT.mp4|gif")
    if args.record and Path(args.record).suffix.lower() not in _RECORD_SUFFIXES:
        return _usage_error(f"--record {args.record}: the video must end in .mp4 or .gif")
    if args.viewer and args.record:
        # Untried together: the viewer's window and the offscreen renderer each make an OpenGL context.
        return _usage_error("--viewer and --record: use one at a time")
    if args.viewer:
        from secrun.report.viewer import display_problem

        problem = display_problem()
        if problem:
            return _usage_error(f"--viewer: {problem}")
    if args.scene == DEFAULT_SCENE:
        args.scene = str(default_scene_path(path))
    if not Path(args.scene).is_file():
        return _usage_error(f"--scene {args.scene}: no such scene file")
    # The trace is checked with the other arguments, before any scene is built.
    problem = args.trace and output_problem(
        args.trace, {"the action file": path, "the scene file": args.scene}
    )
    if problem:
        return _usage_error(f"cannot write the trace {args.trace}: {problem}")
    if args.record:
        problem = _video_problem(args.record, path, args.scene, args.trace)
        if problem:
            return _usage_error(f"cannot write the video {args.record}: {problem}")
        # MuJoCo takes its OpenGL backend when it is imported, which it is not yet (see secrun.report.gl).
        from secrun.report.gl import choose_backend

        choose_backend()
    args.machine, args.action_model, args.action_doc = machine, checked.action, checked.doc
    # Imported only for a run, so that showing a machine never loads MuJoCo, Pinocchio or mink.
    from secrun.cli import run as runner

    return int(runner.run(args))


def _video_problem(video: str, action: Path, scene: str, trace: str | None) -> str | None:
    """Why the video cannot be written where it is asked for (an input, the trace), or None."""
    if trace and Path(video).resolve() == Path(trace).resolve():
        return "it is also the trace"
    return output_problem(video, {"the action file": action, "the scene file": scene})


def _or_command(name: str) -> str:
    """A bare word may be a mistyped command or shipped action: say which there are."""
    if Path(name).suffix or len(Path(name).parts) != 1:
        return ""
    return f" (nor a command: {', '.join(COMMANDS)}; nor a shipped action: {', '.join(shipped_actions())})"
