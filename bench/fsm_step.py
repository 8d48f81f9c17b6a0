"""Machine steps per second for put_on: secrun's Machine beside the same Moore machine on `transitions`.

Usage: ``python bench/fsm_step.py [--action actions/put_on.yaml] [--steps 200000] [--rounds 5]``

Both machines get the same input stream, the nominal run of the action with each SEC column held for
``--hold`` ticks, and both do the same work per tick: f1 (compare the inputs with the next column on the
watched rows, move on when they match) and, on entering a state, f2 (fetch its outputs). On reaching the
final state each machine is put back to S1. The table gives the median over interleaved rounds (a noisy
neighbour on the shared cores hits every row alike) and each row's ratio to `transitions`.

Extra rows, for scale: secrun's monitor tick (debounce six rows + failure checks + f1, what the executor
does per tick) and the whole executor loop over a ScriptedWorld.
"""

from __future__ import annotations

import argparse
import statistics
import time
from collections.abc import Callable
from pathlib import Path

from rich.console import Console
from rich.table import Table
from transitions import Machine as TransitionsMachine

from secrun.fsm import Machine, Monitor, compile_file, execute
from secrun.testing import ScriptedWorld

ROOT = Path(__file__).resolve().parents[1]


def _stream(machine: Machine, steps: int, hold: int) -> list[tuple]:
    one_run = [column for column in machine.columns for _ in range(hold)]
    return (one_run * (steps // len(one_run) + 1))[:steps]


def secrun_steps(machine: Machine, stream: list[tuple]) -> int:
    """f1 and f2 of secrun's Machine over the stream; returns the transitions taken (as a check)."""
    f1, f2, last = machine.f1, machine.f2, machine.last
    state, taken, outputs = 0, 0, ()
    for u in stream:
        nxt = f1(state, u)
        if nxt != state:
            taken += 1
            outputs = f2(nxt)
            state = 0 if nxt == last else nxt
    assert outputs == ()
    return taken


def secrun_monitor_ticks(machine: Machine, stream: list[tuple]) -> int:
    """What the executor does per tick: debounce, check for violations on change, f1."""
    monitor = Monitor(machine)
    f1, last, first = machine.f1, machine.last, machine.columns[0]
    state, taken = 0, 0
    for u in stream:
        if state == last:
            if u is not first:
                continue
            state, monitor = 0, Monitor(machine)  # the next run of the stream begins
        if monitor.observe(u):
            if monitor.violation(state, 0.0, None) is not None:
                raise AssertionError("the nominal stream must not fail")
            nxt = f1(state, monitor.values)
            if nxt != state:
                taken += 1
                machine.f2(nxt)
                state = nxt
    return taken


def transitions_machine(machine: Machine) -> tuple[object, Callable[[tuple], object]]:
    """The same Moore machine on `transitions`: a conditional transition per edge, outputs on enter."""

    class Model:
        outputs: tuple = ()

    model = Model()
    # The same C-speed row picker secrun uses, so the rows compare the machines, not the comparison.
    pick = machine.pick
    targets = [pick(column) for column in machine.columns]

    def condition(target: tuple) -> Callable[[tuple], bool]:
        return lambda u: pick(u) == target

    def entering(state: int) -> Callable[[tuple], None]:
        def set_outputs(u: tuple) -> None:
            model.outputs = machine.f2(state)

        return set_outputs

    fsm = TransitionsMachine(
        model=model,
        states=list(machine.states),
        initial=machine.states[0],
        auto_transitions=False,
        ignore_invalid_triggers=True,
    )
    for i in range(machine.last):
        fsm.add_transition(
            "sense",
            machine.states[i],
            machine.states[i + 1],
            conditions=[condition(targets[i + 1])],
            after=[entering(i + 1)],
        )
    fsm.add_transition("reset", machine.states[-1], machine.states[0])
    return model, model.sense  # type: ignore[attr-defined]


def transitions_steps(machine: Machine, stream: list[tuple]) -> int:
    model, sense = transitions_machine(machine)
    final = machine.states[-1]
    taken = 0
    for u in stream:
        if sense(u):
            taken += 1
            if model.state == final:  # type: ignore[attr-defined]
                model.reset()  # type: ignore[attr-defined]
    return taken


def executor_ticks(machine: Machine, _stream: list[tuple]) -> int:
    """Whole runs of execute() on a nominal ScriptedWorld; returns the ticks it stepped."""
    world = ScriptedWorld.nominal(machine, durations=1.0)
    execute(machine, world)
    return round(world.time / world.dt)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--action", type=Path, default=ROOT / "actions" / "put_on.yaml")
    parser.add_argument("--steps", type=int, default=200_000)
    parser.add_argument("--hold", type=int, default=50, help="ticks each column is held in the stream")
    parser.add_argument("--rounds", type=int, default=5)
    args = parser.parse_args()

    machine = compile_file(args.action)
    stream = _stream(machine, args.steps, args.hold)
    rows: dict[str, Callable[[Machine, list[tuple]], int]] = {
        "transitions Machine (f1 + f2)": transitions_steps,
        "secrun Machine (f1 + f2)": secrun_steps,
        "secrun Monitor tick (debounce + checks + f1)": secrun_monitor_ticks,
        "secrun execute() on a ScriptedWorld": executor_ticks,
    }
    checks = {name: run(machine, stream) for name, run in rows.items()}
    assert checks["secrun Machine (f1 + f2)"] == checks["transitions Machine (f1 + f2)"], checks

    rates: dict[str, list[float]] = {name: [] for name in rows}
    for _ in range(args.rounds):
        for name, run in rows.items():
            start = time.perf_counter()
            ticks = run(machine, stream)
            elapsed = time.perf_counter() - start
            rates[name].append(
                (len(stream) if name != "secrun execute() on a ScriptedWorld" else ticks) / elapsed
            )

    baseline = statistics.median(rates["transitions Machine (f1 + f2)"])
    table = Table(
        title=f"{machine.name}: machine steps per second ({len(stream):,} inputs, "
        f"median of {args.rounds} interleaved rounds)"
    )
    table.add_column("machine")
    table.add_column("steps / s", justify="right")
    table.add_column("µs / step", justify="right")
    table.add_column("× transitions", justify="right")
    for name in rows:
        rate = statistics.median(rates[name])
        table.add_row(name, f"{rate:,.0f}", f"{1e6 / rate:.3f}", f"{rate / baseline:.2f}")
    console = Console()
    console.print(table)
    ratio = statistics.median(rates["secrun Machine (f1 + f2)"]) / baseline
    console.print(
        f"secrun Machine / transitions = {ratio:.1f}x "
        f"({'at least as fast' if ratio >= 1 else 'SLOWER'}: goal >= 1)"
    )


if __name__ == "__main__":
    main()
