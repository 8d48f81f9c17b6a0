"""Run a task: its steps one after another in one MuJoCo world, the roles bound anew for each step.

    secrun task actions/tasks/tidy_table.yaml          the nominal scene
    secrun task tidy_table --seed 3                    a shipped task by name; the scene's variant 3
        --trace task.jsonl                             one trace of the whole task (docs/trace.md, "Tasks")
        --inject 2/slip@S3:after=0.2                   a fault in a step, by its number or its action's name
        --retry N  --viewer  --record task.mp4         as for a single action, over the whole task

The task is linted first (its steps' bindings, the chain from step to step): every error one located line,
exit 2, before anything is built. Each step prints its transitions as it runs (the live view of a single
action, :class:`secrun.report.live.LiveView`) and, in a task of several steps, a heading before it and a
report when it ends; the task's summary comes last. A step that fails ends the task (the later steps do
not run): its diagnosis, naming the step, its action, the state and the relation, is also one line on
stderr.

Exit 0 every step succeeded, 1 a step failed, 2 bad input or usage.
"""

from __future__ import annotations

import argparse
import os
import sys
from pathlib import Path
from typing import TYPE_CHECKING

from secrun.cli import outputs
from secrun.paths import TASKS, task_file
from secrun.spec.task_lint import check_task_file

if TYPE_CHECKING:
    from secrun.fsm import Hook, Machine
    from secrun.report.trace import TraceWriter
    from secrun.runs.task import StepHooks
    from secrun.sim.task_scene import TaskWorld
    from secrun.sim.world import MujocoWorld


#: This command's line of ``secrun --help``, and where it stands among them.
USAGE = "secrun task TASK.yaml [--seed N] [--inject F]      run a chained task, step by step"
ORDER = 10


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("task", metavar="TASK.yaml", help="the task file, or the name of a shipped task")
    outputs.add_arguments(
        parser,
        what="task",
        inject_metavar="STEP/FAULT[@STATE][:k=v,...]",
        inject_example="2/slip@S3:after=0.2 (the step by its number, or its action's name)",
    )


def _usage_error(message: str) -> int:
    print(f"secrun task: error: {message}", file=sys.stderr)
    return 2


def run(args: argparse.Namespace) -> int:
    path = task_file(args.task)
    if not path.is_file():
        shipped = ", ".join(sorted(p.stem for p in TASKS.glob("*.yaml"))) or "none"
        return _usage_error(f"{path}: no such task file (nor a shipped task: {shipped})")
    problem = outputs.problem(args, {"the task file": path})
    if problem:
        return _usage_error(problem)
    # Every error of the task file (its steps' bindings, the chain) at once, before anything is built.
    task = check_task_file(path).run_by(args.robot)
    # Imported only to run, so that a bad task file is refused without loading MuJoCo.
    from rich.console import Console

    from secrun.fsm import compile_action
    from secrun.report.live import LiveView, task_table
    from secrun.report.trace import TraceWriter, task_summary
    from secrun.runs.task import run_task, step_actions_of, step_faults

    actions = step_actions_of(task)
    machines = [compile_action(a) for a in actions]
    # A fault that names no step, or does not exist in its step's action, is bad input found before physics.
    step_faults(task, args.inject, machines)
    console = Console(highlight=False, soft_wrap=True)
    writers: list[TraceWriter] = []

    def trace(world: TaskWorld) -> StepHooks | None:
        if not args.trace:
            return None
        writers.append(TraceWriter(args.trace, world, scene=path, seed=args.seed))
        return writers[0].step_hooks

    live = LiveView(console=console, steps=len(task.steps))
    shown = outputs.Outputs(args)

    def on_step(index: int, world: MujocoWorld, machine: Machine) -> list[Hook]:
        return [*live.step_hooks(index, world, machine), *shown.step_hooks(index, world, machine)]

    try:
        result = run_task(
            task,
            seed=args.seed,
            actions=actions,
            faults=args.inject,
            retry=args.retry,
            on_step=on_step,
            on_ready=trace,
        )
        for writer in writers:
            writer.summary(task_summary(result, path, args.seed))
    finally:
        for writer in writers:
            writer.close()
        shown.finish()
    shown_path = os.path.relpath(path) if Path(path).resolve().is_relative_to(Path.cwd()) else str(path)
    console.print(task_table(result, task=shown_path))
    shown.close_viewer()  # the window stays on the task's end until it is closed
    failed = result.failed
    if failed is None:
        return 0
    why = outputs.why_failed(failed.outcome.failure)
    print(f"secrun: {task.name} failed at step {failed.index + 1} ({failed.action}) {why}", file=sys.stderr)
    return 1
