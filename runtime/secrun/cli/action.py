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

from secrun.cli import COMMANDS, outputs
from secrun.exceptions import finding_lines
from secrun.fsm import compile_action
from secrun.paths import action_file, default_scene_path, shipped_actions
from secrun.report.terminal import print_machine
from secrun.sec.lint import library_warnings
from secrun.spec import check_action_file

#: ``--scene`` given without a value: use the action's default scene.
DEFAULT_SCENE = "<default>"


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
    outputs.add_arguments(
        parser,
        what="run",
        inject_metavar="FAULT[@STATE][:k=v,...]",
        inject_example="knock@S3:role=obj2",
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
        given = outputs.given_run_options(args)
        if given:
            verb = "applies" if len(given) == 1 else "apply"
            return _usage_error(f"{', '.join(given)} {verb} only to a run: add --scene [SCENE]")
        print_machine(machine)
        return 0
    if args.scene == DEFAULT_SCENE:
        args.scene = str(default_scene_path(path))
    if not Path(args.scene).is_file():
        return _usage_error(f"--scene {args.scene}: no such scene file")
    problem = outputs.problem(args, {"the action file": path, "the scene file": args.scene})
    if problem:
        return _usage_error(problem)
    args.machine, args.action_model, args.action_doc = machine, checked.action, checked.doc
    # Imported only for a run, so that showing a machine never loads MuJoCo, Pinocchio or mink.
    from secrun.cli import run as runner

    return int(runner.run(args))


def _or_command(name: str) -> str:
    """A bare word may be a mistyped command or shipped action: say which there are."""
    if Path(name).suffix or len(Path(name).parts) != 1:
        return ""
    return f" (nor a command: {', '.join(COMMANDS)}; nor a shipped action: {', '.join(shipped_actions())})"
