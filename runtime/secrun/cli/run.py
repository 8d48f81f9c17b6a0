"""``secrun ACTION.yaml --scene [SCENE]``: run the action in MuJoCo (wiring only).

Prints each transition live with the relations that changed, then a summary; ``--trace`` writes the JSONL
trace, a whole line per event; ``--viewer`` shows the run in MuJoCo's viewer; ``--record`` films it (its
OpenGL backend chosen by ``secrun.cli.action`` before MuJoCo was imported). Exit 0 success, 1 the action
failed (its diagnosis also one line on stderr), 2 bad input (the scene cannot serve it), a trace or video
that cannot be written, or a viewer that cannot open.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from rich.console import Console

from secrun.cli.outputs import Outputs, why_failed
from secrun.fsm import Hook
from secrun.report.live import LiveView, summary_table
from secrun.report.trace import TraceWriter, run_summary
from secrun.runs.action import run_in_scene
from secrun.sim.faults import build_faults
from secrun.sim.world import MujocoWorld
from secrun.spec import load_scene_for


def run(args: argparse.Namespace) -> int:
    action = args.action_model
    # A misspelt fault is bad input, found before any physics.
    faults = build_faults(args.inject, args.machine)
    # Every problem of the scene file that needs no physics, at once, before anything is built.
    scene = load_scene_for(args.scene, action, args.action_doc, args.robot)
    # soft_wrap: live lines stay whole when piped to a log, whatever the terminal width.
    console = Console(highlight=False, soft_wrap=True)
    writers: list[TraceWriter] = []
    shown = Outputs(args)

    def ready(world: MujocoWorld) -> list[Hook]:
        if args.trace:
            writers.append(TraceWriter(args.trace, world, scene=args.scene, seed=args.seed))
        return [*writers, *shown.hooks(world, args.machine)]

    try:
        result = run_in_scene(
            action,
            scene,
            machine=args.machine,
            seed=args.seed,
            retry=args.retry,
            listener=LiveView(args.machine, console),
            on_ready=ready,
            faults=faults,
        )
        for writer in writers:
            writer.summary(run_summary(result, args.scene, args.seed))
    finally:
        for writer in writers:
            writer.close()
        shown.finish()
    console.print(summary_table(result, action=str(args.action), scene=str(Path(args.scene))))
    shown.close_viewer()  # the window stays on the run's end until it is closed
    if result.outcome.success:
        return 0
    # A script that reads only stderr learns why, in one line.
    print(f"secrun: {action.name} failed {why_failed(result.outcome.failure)}", file=sys.stderr)
    return 1
