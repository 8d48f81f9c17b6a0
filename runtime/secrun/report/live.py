"""The live view of a run on the terminal: one line per transition, retry and failure, then a summary.

A listener for the executor (secrun.fsm.execute); it prints as events arrive, so a person watching a slow
run sees where it is. Each transition line names the relations that changed, old → new, with their sensor.
"""

from __future__ import annotations

from typing import Any

from rich.console import Console
from rich.table import Table
from rich.text import Text

from secrun.fsm import Event, EventKind, Machine
from secrun.runs.action import RunResult
from secrun.spec import pair_label


def _value(v: Any) -> str:
    return "-" if v is None else str(getattr(v, "value", v))


class LiveView:
    """Prints a run's progress as it happens.

    Attributes:
        machine: the machine that runs (for sensor names). console: where it prints.
    """

    def __init__(self, machine: Machine, console: Console | None = None, primitives: bool = False) -> None:
        """Args: machine: the running machine. console: default stdout. primitives: also print each
        primitive's start (verbose)."""
        self.machine = machine
        self.console = console or Console(highlight=False, soft_wrap=True)
        self.primitives = primitives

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


def summary_table(result: RunResult, *, action: str, scene: str) -> Table:
    """The closing summary of a run: result, sim time, wall time, real-time factor."""
    outcome, seed = result.outcome, result.seed
    table = Table(show_header=False, box=None, pad_edge=False)
    table.add_column(style="bold")
    table.add_column()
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
