"""The live view of a task on the terminal: a heading per step, the step's transitions as they happen (the
run's own :class:`~secrun.report.live.LiveView`), a report when the step ends, and the task's summary.
"""

from __future__ import annotations

from rich.console import Console
from rich.table import Table
from rich.text import Text

from secrun.fsm import Hook, Machine, Outcome
from secrun.fsm.hooks import ListenerHook
from secrun.report.live import LiveView
from secrun.runs.task import TaskResult
from secrun.sim.world import MujocoWorld
from secrun.spec.task import Task


class TaskLiveView:
    """Prints each step of a task as it runs; :meth:`step_hooks` is a ``run_task`` ``on_step``."""

    def __init__(self, task: Task, console: Console | None = None) -> None:
        self.task = task
        self.console = console or Console(highlight=False, soft_wrap=True)

    def step_hooks(self, index: int, world: MujocoWorld, machine: Machine) -> list[Hook]:
        """Prints the step's heading; the hooks print its transitions and, at its end, its report."""
        names = ", ".join(f"{role.value}={obj.name}" for role, obj in world.built.objects.items())
        self.console.print(
            Text(f"step {index + 1}/{len(self.task.steps)}: {machine.name} ({names})", style="bold")
        )
        return [ListenerHook(LiveView(machine, self.console)), _StepEnd(self.console, index, machine.name)]


class _StepEnd(Hook):
    def __init__(self, console: Console, index: int, action: str) -> None:
        self.console, self.index, self.action = console, index, action

    def on_end(self, outcome: Outcome) -> None:
        self.console.print(step_table(self.index, self.action, outcome))


def step_table(index: int, action: str, outcome: Outcome) -> Table:
    """One step's report: its result (and why it failed), the states it went through, its sim time."""
    table = Table(show_header=False, box=None, pad_edge=False)
    table.add_column(style="bold")
    table.add_column()
    failure = outcome.failure
    if outcome.success:
        table.add_row("  result", Text("success", style="green"))
    else:
        kind = failure.kind.value if failure is not None else "unfinished"
        table.add_row("  result", Text(f"step {index + 1} ({action}) failed ({kind})", style="bold red"))
        if failure is not None:
            table.add_row("  why", failure.sentence)
    retries = f"  ({outcome.retries} retries)" if outcome.retries else ""
    table.add_row("  states", " → ".join(outcome.visited) + retries)
    table.add_row("  sim time", f"{outcome.time:.2f} s")
    return table


def task_table(result: TaskResult, *, task: str) -> Table:
    """The closing summary of a task: result, steps done, sim and wall time, real-time factor."""
    table = Table(show_header=False, box=None, pad_edge=False)
    table.add_column(style="bold")
    table.add_column()
    failed = result.failed
    if result.success:
        table.add_row("result", Text("success", style="bold green"))
    elif failed is not None:
        kind = failed.outcome.failure.kind.value if failed.outcome.failure else "unfinished"
        table.add_row(
            "result", Text(f"failed at step {failed.index + 1} ({failed.action}, {kind})", style="bold red")
        )
    seed = "" if result.seed is None else f" (randomised, seed {result.seed})"
    table.add_row("task", task + seed)
    done = sum(s.success for s in result.steps)
    table.add_row(
        "steps",
        f"{done} of {len(result.task.steps)} succeeded: " + " → ".join(s.action for s in result.steps),
    )
    wall = sum(s.wall_time for s in result.steps)
    table.add_row("sim time", f"{result.sim_time:.2f} s")
    table.add_row("wall time", f"{wall:.2f} s (+{result.setup_time:.2f} s to build and settle the world)")
    table.add_row("real-time factor", f"{result.sim_time / wall:.1f}×" if wall > 0 else "-")
    return table


__all__ = ("TaskLiveView", "step_table", "task_table")
