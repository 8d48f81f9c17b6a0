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
from typing import TYPE_CHECKING

from rich.console import Console

from secrun.cli import options
from secrun.fsm import Hook
from secrun.report.live import LiveView, summary_table
from secrun.report.trace import TraceWriter, run_summary
from secrun.runs.action import run_in_scene
from secrun.sim.faults import build_faults
from secrun.sim.world import MujocoWorld
from secrun.spec import load_scene_for

if TYPE_CHECKING:
    from secrun.report.video import Recorder
    from secrun.report.viewer import Viewer


def run(args: argparse.Namespace) -> int:
    action = args.action_model
    # A misspelt fault is bad input, found before any physics.
    faults = build_faults(args.inject, args.machine)
    # Every problem of the scene file that needs no physics, at once, before anything is built.
    scene = load_scene_for(args.scene, action, args.action_doc, args.robot)
    # soft_wrap: live lines stay whole when piped to a log, whatever the terminal width.
    console = Console(highlight=False, soft_wrap=True)
    writers: list[TraceWriter | Recorder] = []
    viewers: list[Viewer] = []

    def outputs(world: MujocoWorld) -> list[Hook]:
        if args.trace:
            writers.append(TraceWriter(args.trace, world, scene=args.scene, seed=args.seed))
        if args.record:
            # Imported only to record, so that a run without a video never loads imageio.
            from secrun.report.video import Recorder

            fps = args.fps or options.DEFAULT_FPS
            size = args.size or options.DEFAULT_SIZE
            writers.append(Recorder(world, args.record, args.machine, fps=fps, size=size))
        if args.viewer:
            from secrun.report.viewer import Viewer

            viewers.append(Viewer(world, args.machine))
        return [*writers, *viewers]

    try:
        result = run_in_scene(
            action,
            scene,
            machine=args.machine,
            seed=args.seed,
            retry=args.retry,
            listener=LiveView(args.machine, console),
            on_ready=outputs,
            faults=faults,
        )
        for writer in writers:
            if isinstance(writer, TraceWriter):
                writer.summary(run_summary(result, args.scene, args.seed))
    finally:
        for writer in writers:
            writer.close()
    console.print(summary_table(result, action=str(args.action), scene=str(Path(args.scene))))
    for viewer in viewers:
        viewer.close()  # the window stays on the run's end until it is closed
    if result.outcome.success:
        return 0
    # A script that reads only stderr learns why, in one line.
    failure = result.outcome.failure
    why = (
        f"({failure.kind.value}): {' '.join(failure.sentence.split())}"
        if failure
        else "before its last state"
    )
    print(f"secrun: {action.name} failed {why}", file=sys.stderr)
    return 1
