"""A task against its steps run alone: what one persistent world and the task's trace cost.

Usage: ``python bench/task.py [--task tidy_table] [--rounds 5]``

Three ways of running the same actions, interleaved round by round so that a noisy neighbour on the shared
cores hits them alike: each step's action alone in its own default scene (``run_in_scene``, a world built
and settled per action: the baseline), the task in its one world (``run_task``), and the task with its
trace (snapshots over every pair of the task's objects). The table gives each one's median wall time over
the rounds, its sim time, and its wall time relative to the baseline measured in the same run.

What to expect: every step of a task simulates every object of the task, not only the two or three its
action uses, so a step costs what its whole world costs. In tidy_table's world one ``mj_step`` took 64 µs
against 19 µs for put_on's cup and bucket alone (the cover's twelve wall boxes make 48 contacts with the
table: 26 µs of it), and the 33 contact sensors of every object pair and pad add about 0.7 µs each.
"""

from __future__ import annotations

import argparse
import statistics
import tempfile
import time
from collections.abc import Callable
from pathlib import Path

from rich.console import Console
from rich.table import Table

from secrun.paths import ACTIONS, TASKS, default_scene_path
from secrun.report.trace import TraceWriter
from secrun.runs.action import run_in_scene
from secrun.runs.task import StepHooks, run_task, step_actions_of
from secrun.sim.task_scene import TaskWorld
from secrun.spec import load_scene_file
from secrun.spec.task import Task, load_task_file


def alone(task: Task) -> float:
    """Each step's action in its own default scene; returns the sim time [s]."""
    sim = 0.0
    for action in step_actions_of(task):
        scene = load_scene_file(default_scene_path(ACTIONS / f"{action.name}.yaml"))
        result = run_in_scene(action, scene)
        assert result.outcome.success, f"{action.name} failed alone"
        sim += result.sim_time
    return sim


def chained(task: Task) -> float:
    result = run_task(task)
    assert result.success, "the task failed"
    return result.sim_time


def traced(task: Task, folder: Path) -> float:
    writers: list[TraceWriter] = []

    def ready(world: TaskWorld) -> StepHooks:
        writers.append(TraceWriter(folder / "task.jsonl", world))
        return writers[0].step_hooks

    result = run_task(task, on_ready=ready)
    writers[0].close()
    assert result.success, "the task failed"
    return result.sim_time


def main() -> None:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("--task", default="tidy_table", help="a shipped task (default tidy_table)")
    parser.add_argument("--rounds", type=int, default=5, help="rounds (default 5)")
    args = parser.parse_args()
    task = load_task_file(TASKS / f"{args.task}.yaml")
    with tempfile.TemporaryDirectory() as tmp:
        stages: dict[str, Callable[[], float]] = {
            "each action alone, its own scene": lambda: alone(task),
            "the task, one world": lambda: chained(task),
            "the task, one world, traced": lambda: traced(task, Path(tmp)),
        }
        walls: dict[str, list[float]] = {name: [] for name in stages}
        sims: dict[str, float] = {}
        for _ in range(args.rounds):
            for name, stage in stages.items():
                began = time.perf_counter()
                sims[name] = stage()
                walls[name].append(time.perf_counter() - began)
    base = statistics.median(walls["each action alone, its own scene"])
    table = Table(title=f"{args.task}: {len(task.steps)} steps, median of {args.rounds} rounds")
    for column in ("run", "sim time [s]", "wall time [s]", "× baseline"):
        table.add_column(column, justify="left" if column == "run" else "right")
    for name in stages:
        wall = statistics.median(walls[name])
        table.add_row(name, f"{sims[name]:.1f}", f"{wall:.2f}", f"{wall / base:.2f}")
    Console().print(table)


if __name__ == "__main__":
    main()
