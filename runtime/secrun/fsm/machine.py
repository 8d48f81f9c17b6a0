"""The Moore machine an action compiles to (seed 002 §II-C): (S, U, Y, f1, f2, s1).

States S1..Sm are the SEC's columns, the inputs U are the six relations R1..R6, the outputs Y(i) are the
primitives of state i. ``f1`` is the seed's eq. (1) with the dont_care rows masked out; ``f2`` is eq. (2).

States are indexed from 0 inside the machine (``s1 = 0`` is S1), as the executor walks them; names
("S3") are what people read. Everything the executor's hot loop touches is precomputed here as plain
tuples, so a tick never reaches into pydantic models.
"""

from __future__ import annotations

import operator
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from pathlib import Path

from secrun.exceptions import CompileError
from secrun.sec import sec_of_action
from secrun.spec import Action, Primitive, RelationType, RelationValue, Role, Sensor, load_action, pair_label

Column = tuple[RelationValue, ...]
#: The relation values by their integer codes in a chain (:attr:`secrun.sec.Sec.codes`: N=0, T=1, A=2).
_VALUES = tuple(RelationValue)


def _picker(rows: Sequence[int]) -> Callable[[Sequence[RelationValue]], tuple[RelationValue, ...]]:
    """A C-speed function that picks ``rows`` out of a relation vector, always as a tuple."""
    if not rows:
        return lambda u: ()
    if len(rows) == 1:
        (row,) = rows
        return lambda u: (u[row],)
    return operator.itemgetter(*rows)  # type: ignore[return-value]


@dataclass(frozen=True, eq=False)
class Machine:
    """A compiled action. Build it with :func:`compile_action` or :func:`compile_file`.

    Attributes:
        name: the action's name.
        source: the file it came from (or ``<action>``), for messages.
        states: the state names S1..Sm.
        columns: the SEC column of each state, six values in row order R1..R6.
        types: each row's relation type.
        sensors: each row's sensor.
        mask: per row, True when it is watched (type is not dont_care).
        outputs: Y(i) of each state; the last is empty.
        timeouts: the longest time allowed in each state [s].
        settle: after Y(i) ends, how long the inputs may take to reach column i+1 [s].
        debounce: samples a new relation value must hold before it counts.
        retry: re-runs of Y(i) after a postcondition failure.
        roles: the capability words of each role (``{"tool": "hand", ...}``), for failure sentences.
        description: the action's grammar sentence (or description), for titles.
    """

    name: str
    source: str
    states: tuple[str, ...]
    columns: tuple[Column, ...]
    types: tuple[RelationType, ...]
    sensors: tuple[Sensor, ...]
    mask: tuple[bool, ...]
    outputs: tuple[tuple[Primitive, ...], ...]
    timeouts: tuple[float, ...]
    settle: float
    debounce: int
    retry: int
    roles: dict[str, str] = field(default_factory=dict)
    description: str = ""

    # Derived in __post_init__ from the fields above.
    watched: tuple[int, ...] = field(init=False, repr=False)
    """Rows that are not dont_care, in order."""
    constant_rows: tuple[int, ...] = field(init=False, repr=False)
    variable_rows: tuple[int, ...] = field(init=False, repr=False)
    pick: Callable[[Sequence[RelationValue]], tuple[RelationValue, ...]] = field(init=False, repr=False)
    """Picks the watched rows out of a relation vector."""
    _targets: tuple[tuple[RelationValue, ...], ...] = field(init=False, repr=False)

    def __post_init__(self) -> None:
        watched = tuple(r for r, m in enumerate(self.mask) if m)
        pick = _picker(watched)
        set_ = object.__setattr__  # frozen: the derived tables are set once, here
        set_(self, "watched", watched)
        set_(self, "constant_rows", tuple(r for r, t in enumerate(self.types) if t is RelationType.CONSTANT))
        set_(self, "variable_rows", tuple(r for r, t in enumerate(self.types) if t is RelationType.VARIABLE))
        set_(self, "pick", pick)
        set_(self, "_targets", tuple(pick(c) for c in self.columns))

    @property
    def s1(self) -> int:
        """The initial state: S1, index 0."""
        return 0

    @property
    def n_states(self) -> int:
        return len(self.states)

    @property
    def last(self) -> int:
        """Index of the final state."""
        return len(self.states) - 1

    def f1(self, state: int, inputs: Sequence[RelationValue]) -> int:
        """Eq. (1): ``state + 1`` when ``inputs`` equal that column on every watched row, else ``state``."""
        if state < self.last and self.pick(inputs) == self._targets[state + 1]:
            return state + 1
        return state

    def matches(self, state: int, inputs: Sequence[RelationValue]) -> bool:
        """True when ``inputs`` equal column ``state`` on every watched row."""
        return self.pick(inputs) == self._targets[state]

    def f2(self, state: int) -> tuple[Primitive, ...]:
        """Y(state): the primitives to run in ``state``."""
        return self.outputs[state]

    def differing(self, state: int, inputs: Sequence[RelationValue | None]) -> tuple[int, ...]:
        """The watched rows where ``inputs`` differ from column ``state``."""
        column = self.columns[state]
        return tuple(r for r in self.watched if inputs[r] is not column[r])

    def changes(self, state: int) -> tuple[int, ...]:
        """The watched rows that change from column ``state`` to ``state + 1``."""
        return self.differing(state + 1, self.columns[state]) if state < self.last else ()

    def describe_row(self, row: int) -> str:
        return f"{pair_label(row)} ({self.types[row].value}, {self.sensors[row].value})"


def compile_action(action: Action, source: str | Path = "<action>") -> Machine:
    """Compile a (validated) action into its machine, then check the machine as a whole.

    Raises:
        CompileError: the machine could not work; the message names ``source`` and the column.
    """
    source = str(source)
    lengths = {len(r) for r in action.sec.rows()}
    if len(lengths) != 1:
        raise CompileError(
            f"{source}: the SEC rows have different lengths {sorted(lengths)}; every row needs "
            "one value per state"
        )
    chain = sec_of_action(action)
    specs = action.relations.rows()
    columns = tuple(tuple(_VALUES[v] for v in column) for column in chain.codes.T)
    m = chain.n_columns
    machine = Machine(
        name=action.name,
        source=source,
        states=tuple(f"S{i}" for i in range(1, m + 1)),
        columns=columns,
        types=tuple(s.type for s in specs),
        sensors=tuple(s.sensor for s in specs),
        mask=tuple(p not in chain.dont_care for p in chain.pairs),
        outputs=tuple(action.outputs(i) for i in range(1, m + 1)),
        timeouts=tuple(action.timeout_of(i) for i in range(1, m + 1)),
        settle=action.timing.settle,
        debounce=action.thresholds.debounce,
        retry=action.retry,
        roles={role.value: " ".join(c.value for c in action.roles.of(role)) for role in Role},
        description=action.grammar or action.description,
    )
    check_machine(machine, extra_states=[k for k in action.states if k not in machine.states])
    return machine


def compile_file(path: str | Path, *, lint: bool = True) -> Machine:
    """Load (validate, lint) and compile an action file."""
    return compile_action(load_action(path, lint=lint), source=path)


def check_machine(machine: Machine, extra_states: Sequence[str] = ()) -> None:
    """The second pass: the whole machine can run from S1 to its final state.

    Raises:
        CompileError: naming the source file and the column at fault.
    """
    src, cols, m = machine.source, machine.columns, machine.n_states
    if m < 2:
        raise CompileError(f"{src}: S1: the SEC has {m} column; a machine needs a start and a final state")
    if any(len(c) != 6 for c in cols):
        raise CompileError(f"{src}: every SEC column needs six values, one per relation R1..R6")
    if not machine.watched:
        raise CompileError(f"{src}: every relation is dont_care: the machine could never see a change")
    for row in range(6):
        watched = machine.types[row] is not RelationType.DONT_CARE
        if machine.mask[row] != watched:
            raise CompileError(f"{src}: the mask of {machine.describe_row(row)} disagrees with its type")
        values = [c[row] for c in cols]
        if machine.types[row] is RelationType.CONSTANT and len(set(values)) > 1:
            col = next(c for c in range(m) if values[c] is not values[0])
            raise CompileError(
                f"{src}: S{col + 1}: {machine.describe_row(row)} is constant but is "
                f"{values[col].value} here and {values[0].value} in S1"
            )
        if machine.types[row] is RelationType.VARIABLE and len(set(values)) == 1:
            raise CompileError(
                f"{src}: {machine.describe_row(row)} is variable but never changes "
                f"(always {values[0].value}): make it constant"
            )
    for i in range(1, m):
        if not machine.changes(i - 1):
            raise CompileError(
                f"{src}: S{i + 1}: equals S{i} on every watched row, so the machine cannot "
                f"tell them apart and S{m} is unreachable as written; merge the columns or "
                "add the relation that changes"
            )
    if extra_states:
        raise CompileError(
            f"{src}: {extra_states[0]}: outputs for a state the SEC does not have (it has S1..S{m})"
        )
    if machine.outputs[-1]:
        raise CompileError(f"{src}: S{m}: the final state's output must be empty")
    for i in range(m - 1):
        if not machine.outputs[i]:
            raise CompileError(f"{src}: S{i + 1}: no outputs, so nothing would bring the scene to S{i + 2}")
