"""Rich terminal views of a compiled machine (what ``secrun ACTION.yaml`` prints)."""

from __future__ import annotations

from rich.console import Console, Group
from rich.table import Table
from rich.text import Text

from secrun.fsm import Machine
from secrun.spec import RelationType, pair_label

#: How a dont_care cell is shown: the machine never looks at it.
DONT_CARE = "-"


_TYPE_STYLE = {RelationType.CONSTANT: "cyan", RelationType.DONT_CARE: "dim", RelationType.VARIABLE: ""}
_TYPE_MARK = {RelationType.CONSTANT: "const", RelationType.DONT_CARE: "dc", RelationType.VARIABLE: "var"}


def _header(machine: Machine, row: int) -> Text:
    kind = machine.types[row]
    return Text(f"R{row + 1}\n{_TYPE_MARK[kind]}", style=_TYPE_STYLE[kind] or "bold")


def _cell(machine: Machine, state: int, row: int) -> Text:
    if not machine.mask[row]:
        return Text(DONT_CARE, style="dim")
    value = machine.columns[state][row].value
    if machine.types[row] is RelationType.CONSTANT:
        return Text(value, style="cyan")
    changed = state > 0 and machine.columns[state - 1][row] is not machine.columns[state][row]
    return Text(value, style="bold yellow" if changed else "")


def transition_text(machine: Machine, state: int) -> str:
    """What takes ``state`` to the next one, e.g. ``R1 N→T, R5 T→N``; empty for the final state."""
    cols = machine.columns
    return ", ".join(
        f"R{r + 1} {cols[state][r].value}→{cols[state + 1][r].value}" for r in machine.changes(state)
    )


def machine_table(machine: Machine) -> Table:
    """One line per state: the input column it expects, the outputs it runs, and what moves it on."""
    table = Table(
        title=f"{machine.name}: {machine.n_states} states (expected inputs, dont_care as '{DONT_CARE}')",
        title_justify="left",
        show_lines=True,
    )
    table.add_column("state", style="bold")
    for row in range(6):
        table.add_column(_header(machine, row), justify="center")
    table.add_column("outputs Y(i)", overflow="fold", ratio=3)
    table.add_column("moves on when", overflow="fold", ratio=2)
    for i, name in enumerate(machine.states):
        outputs = "\n".join(p.label for p in machine.outputs[i]) or Text("none: final", style="dim")
        moves = f"{transition_text(machine, i)} → {machine.states[i + 1]}" if i < machine.last else "done"
        table.add_row(name, *(_cell(machine, i, r) for r in range(6)), outputs, moves)
    return table


def machine_summary(machine: Machine) -> Text:
    """The lines under the table: the relations, constant and ignored rows, timing."""
    text = Text()
    for row in range(6):
        kind = machine.types[row]
        text.append(
            f"{pair_label(row):<17} {kind.value:<9} {machine.sensors[row].value}\n", style=_TYPE_STYLE[kind]
        )
    constants = [f"R{r + 1} = {machine.columns[0][r].value}" for r in machine.constant_rows]
    ignored = [f"R{r + 1}" for r in range(6) if not machine.mask[r]]
    text.append("constant (must hold throughout): ", style="cyan")
    text.append(", ".join(constants) or "none")
    text.append("\ndont_care (not watched, shown as '-'): ", style="dim")
    text.append(", ".join(ignored) or "none")
    timeouts = sorted(set(machine.timeouts))
    text.append(
        f"\ndebounce {machine.debounce} samples, settle {machine.settle:g} s, retry {machine.retry}, "
        f"timeout {' / '.join(f'{t:g}' for t in timeouts)} s per state"
    )
    return text


def print_machine(machine: Machine, console: Console | None = None) -> None:
    """Print the machine's table and summary."""
    (console or Console()).print(Group(machine_table(machine), machine_summary(machine)))
