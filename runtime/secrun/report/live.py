"""The live view of a piece of work on the terminal, a single action or a task: one line per transition,
retry and failure, then a summary.

A listener for the executor (secrun.fsm.execute); it prints as events arrive, so a person watching a slow
run sees where it is. Each transition line names the relations that changed, old → new, with their sensor.
Work of several steps (a task) gets a heading per step and a report when the step ends
(:meth:`LiveView.step_hooks`, a ``run_task`` ``on_step``); the closing summary is :func:`summary_table` for
a single action, :func:`task_table` for a task.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

from rich.console import Console
from rich.table import Table
from rich.text import Text

from secrun.fsm import Event, EventKind, Hook, Machine, Outcome
from secrun.fsm.hooks import ListenerHook
from secrun.runs.action import RunResult
from secrun.spec import pair_label

if TYPE_CHECKING:
    from secrun.runs.task import TaskResult
    from secrun.sim.world import MujocoWorld


def _value(v: Any) -> str:
    return "-" if v is None else str(getattr(v, "value", v))


class LiveView:
    """Prints the progress of a run, or of each step of a task, as it happens.

    Attributes:
        machine: the machine that runs (for sensor names; each step's, from :meth:`step_hooks`).
        console: where it prints. steps: how many steps the work has (1: a single action).
    """

    def __init__(
        self,
        machine: Machine | None = None,
        console: Console | None = None,
        primitives: bool = False,
        *,
        steps: int = 1,
    ) -> None:
        """Args: machine: the running machine (None: each step's, given to :meth:`step_hooks`). console:
        default stdout. primitives: also print each primitive's start (verbose). steps: the work's steps."""
        self.machine = machine  # type: ignore[assignment]
        self.console = console or Console(highlight=False, soft_wrap=True)
        self.primitives = primitives
        self.steps = steps

    def step_hooks(self, index: int, world: MujocoWorld, machine: Machine) -> list[Hook]:
        """Step ``index`` about to run: its heading when the work has several steps; the hooks print its
        transitions and, at its end, its report."""
        self.machine = machine
        if self.steps == 1:
            return [ListenerHook(self)]
        names = ", ".join(f"{role.value}={obj.name}" for role, obj in world.built.objects.items())
        self.console.print(Text(f"step {index + 1}/{self.steps}: {machine.name} ({names})", style="bold"))
        return [ListenerHook(self), _StepEnd(self.console, index, machine.name)]

    def __call__(self, event: Event) -> None:
        kind = event.kind
        if kind is EventKind.START:
            self.console.print(
                f"[bold]{self.machine.name}[/]: {len(self.machine.states)} states, starting in S1"
            )
        elif kind is EventKind.TRANSITION:
            self._transition(event)
        elif kind is EventKind.PRIMITIVE_START and self.primitives:
            self.console.print(f"{event.time:8.2f} s  {event.state}  [dim]{event.data.get('primitive')}[/]")
        elif kind is EventKind.RETRY:
            attempt = event.data.get("attempt")
            self.console.print(
                f"{event.time:8.2f} s  {event.state}  [yellow]retry {attempt}[/]: "
                f"{event.data.get('sentence', 'the state did not reach its next column')}"
            )
        elif kind is EventKind.FAULT:
            data = event.data
            what = {"onset": "fault", "clear": "fault cleared", "not_made": "fault not made"}.get(
                data.get("phase"), "fault"
            )
            detail = data.get("reason") or data.get("target", "")
            self.console.print(
                f"{event.time:8.2f} s  {event.state}  [magenta]{what}[/] {data.get('fault', '')}: {detail}"
            )
        elif kind is EventKind.FAILURE:
            self.console.print(
                f"{event.time:8.2f} s  {event.state}  [bold red]{_value(event.data.get('kind'))}[/]: "
                f"{event.data.get('sentence', '')}"
            )

    def _transition(self, event: Event) -> None:
        rows = event.data.get("rows", ())
        # What changed from is the column the machine was in: those rows held it until now.
        before = self.machine.columns[self.machine.states.index(event.data.get("from"))]
        changes = [
            f"{pair_label(row)} {_value(before[row])}→{_value(event.relations[row])} "
            f"({self.machine.sensors[row].value})"
            for row in rows
        ]
        line = Text(f"{event.time:8.2f} s  {event.data.get('from')} → {event.data.get('to')}  ")
        line.append(", ".join(changes) if changes else "(no watched change)", style="cyan")
        self.console.print(line)


def _report() -> Table:
    """A report's table: names in bold, then their values; no header, no box."""
    table = Table(show_header=False, box=None, pad_edge=False)
    table.add_column(style="bold")
    table.add_column()
    return table


def summary_table(result: RunResult, *, action: str, scene: str) -> Table:
    """The closing summary of a run: result, sim time, wall time, real-time factor."""
    outcome, seed = result.outcome, result.seed
    table = _report()
    if outcome.success:
        table.add_row("result", Text("success", style="bold green"))
    else:
        failure = outcome.failure
        table.add_row(
            "result", Text(f"failed ({_value(failure.kind) if failure else 'unknown'})", style="bold red")
        )
        if failure is not None:
            table.add_row("why", failure.sentence)
    table.add_row("action", action)
    table.add_row("scene", scene + ("" if seed is None else f" (randomised, seed {seed})"))
    table.add_row(
        "states", " → ".join(outcome.visited) + (f"  ({outcome.retries} retries)" if outcome.retries else "")
    )
    table.add_row("sim time", f"{result.sim_time:.2f} s")
    table.add_row(
        "wall time", f"{result.wall_time:.2f} s (+{result.setup_time:.2f} s to build and settle the scene)"
    )
    table.add_row("real-time factor", f"{result.real_time_factor:.1f}×")
    return table


class _StepEnd(Hook):
    def __init__(self, console: Console, index: int, action: str) -> None:
        self.console, self.index, self.action = console, index, action

    def on_end(self, outcome: Outcome) -> None:
        self.console.print(step_table(self.index, self.action, outcome))


def step_table(index: int, action: str, outcome: Outcome) -> Table:
    """One step's report: its result (and why it failed), the states it went through, its sim time."""
    table = _report()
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
    table = _report()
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


__all__ = ("LiveView", "step_table", "summary_table", "task_table")
