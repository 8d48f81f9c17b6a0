"""A scripted world, to test an action's logic (its machine, monitor and failures) without physics.

:class:`ScriptedWorld` implements the :class:`secrun.fsm.World` protocol from a script instead of MuJoCo:
the relations it senses come from the script, and each primitive "runs" for a set duration. Two kinds
of script:

- a **timeline**: segments ``(duration_s, relations)`` played one after the other against the clock,
  whatever the machine does (the last segment holds forever);
- **per-state scripts**: what the world shows after the machine starts a state's outputs, so the world
  *reacts* to the machine as physics would: ``{state_index: [attempt_1_segments, attempt_2_segments, ...]}``
  (the last attempt's script serves any later retry; a state with no script holds what was shown).

Relations are written as six values, ``"N T T T N N"``, ``"NTTTNN"`` or a tuple of ``RelationValue``.

A world that follows the chain, with one state scripted otherwise, is ``ScriptedWorld.nominal(machine,
scripts={state: [[(seconds, relations), ...]]})``; the package's docstring (:mod:`secrun.testing`) shows it.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence

from secrun.exceptions import PrimitiveError, SecrunError
from secrun.fsm.machine import Machine
from secrun.fsm.world import Progress, Relations, Shortfall
from secrun.spec import Primitive, RelationValue

__all__ = (
    "DEFAULT_DT",
    "DEFAULT_DURATION",
    "RelationsLike",
    "ScriptedWorld",
    "Segment",
    "column_with",
    "duration_of",
    "other_value",
    "relations",
)

#: Six relation values, in any of the accepted spellings.
RelationsLike = str | Sequence[RelationValue | str]
#: ``(duration_s, relations)``: show ``relations`` for ``duration_s`` seconds.
Segment = tuple[float, RelationsLike]

#: Seconds each primitive runs when no duration is given.
DEFAULT_DURATION = 0.1
#: The scripted control period [s]: the MuJoCo world's control tick, so debounce windows last as long.
DEFAULT_DT = 0.02


def relations(value: RelationsLike) -> Relations:
    """Six relation values from ``"N T T T N N"``, ``"NTTTNN"`` or a sequence of values."""
    __tracebackhide__ = True
    items = value.split() if isinstance(value, str) and " " in value.strip() else list(value)
    try:
        parsed = tuple(v if isinstance(v, RelationValue) else RelationValue(str(v).strip()) for v in items)
    except ValueError:
        raise SecrunError(f"relations {value!r}: each value must be N, T or A") from None
    if len(parsed) != 6:
        raise SecrunError(f"relations {value!r}: need six values (R1..R6), got {len(parsed)}")
    return parsed  # type: ignore[return-value]


def column_with(column: RelationsLike, changes: Mapping[int, RelationValue | str]) -> Relations:
    """``column`` with some rows (0-based) set to other values: a quick way to script a fault."""
    __tracebackhide__ = True
    values = list(relations(column))
    for row, value in changes.items():
        values[row] = RelationValue(value)
    return relations(values)


def other_value(*values: RelationValue) -> RelationValue:
    """A relation value that is none of ``values`` (N, T, A are tried in that order)."""
    return next(v for v in RelationValue if v not in values)


def _ticks(primitive: Primitive, durations: float | Mapping[str, float], dt: float) -> int:
    """Whole control ticks a primitive runs (at least one)."""
    if isinstance(durations, Mapping):
        seconds = durations.get(primitive.label, durations.get(primitive.kind, DEFAULT_DURATION))
    else:
        seconds = durations
    return max(1, math.ceil(seconds / dt - 1e-9))


def duration_of(
    outputs: Sequence[Primitive],
    durations: float | Mapping[str, float] = DEFAULT_DURATION,
    dt: float = DEFAULT_DT,
) -> float:
    """How long a scripted world takes to run ``outputs`` [s] (whole ticks)."""
    return sum(_ticks(p, durations, dt) for p in outputs) * dt


class _Clip:
    """Segments laid out on a clock: which relations show at a time since the clip began."""

    def __init__(self, segments: Sequence[Segment]) -> None:
        if not segments:
            raise SecrunError("a script needs at least one segment")
        self.ends: list[float] = []
        self.values: list[Relations] = []
        end = 0.0
        for duration, value in segments:
            if duration < 0 or math.isnan(duration):
                raise SecrunError(f"segment duration {duration!r}: must be a number of seconds >= 0")
            end += duration
            self.ends.append(end)
            self.values.append(relations(value))

    def at(self, t: float) -> Relations:
        # A segment covers [start, end); a tiny tolerance keeps tick-aligned boundaries exact.
        for end, value in zip(self.ends, self.values, strict=True):
            if t < end - 1e-9:
                return value
        return self.values[-1]


class ScriptedWorld:
    """A :class:`secrun.fsm.World` played from a script (see the module docstring).

    Args:
        timeline: segments played against the clock from time 0; or None to use per-state ``scripts``.
        scripts: per-state scripts, ``{state_index: [segments of attempt 1, of attempt 2, ...]}``; the
            segments' clock starts when the state's outputs are started.
        initial: the relations before any script plays (per-state mode; default: the first column).
        durations: seconds per primitive: one number, or a mapping by label (``"move(lifted)"``) or by
            kind (``"move"``); unlisted primitives take :data:`DEFAULT_DURATION`.
        failing: primitive labels that raise :class:`PrimitiveError` when they begin, with the message.
        short: primitive labels that end without doing their part, with the reason (a clause after the
            label: ``"could not open the hand"``); the state's later outputs then do not run, as in MuJoCo.
        dt: the control period [s].
        names: noun phrases for the roles in failure sentences (``{"obj1": "the cup"}``).
    """

    def __init__(
        self,
        timeline: Sequence[Segment] | None = None,
        *,
        scripts: Mapping[int, Sequence[Sequence[Segment]]] | None = None,
        initial: RelationsLike | None = None,
        durations: float | Mapping[str, float] = DEFAULT_DURATION,
        failing: Mapping[str, str] | None = None,
        short: Mapping[str, str] | None = None,
        dt: float = DEFAULT_DT,
        names: Mapping[str, str] | None = None,
    ) -> None:
        if (timeline is None) == (scripts is None):
            raise SecrunError("give a ScriptedWorld exactly one of a timeline or per-state scripts")
        if not dt > 0:
            raise SecrunError(f"dt {dt!r}: must be a positive number of seconds")
        self._dt = dt
        self._ticks = 0
        self._timeline = _Clip(timeline) if timeline is not None else None
        self._scripts = {i: [_Clip(a) for a in attempts] for i, attempts in (scripts or {}).items()}
        self._names = dict(names or {})
        self._durations = durations
        self._failing = dict(failing or {})
        self._short = dict(short or {})
        self._shown: Relations | None = relations(initial) if initial is not None else None
        self._clip: _Clip | None = None
        self._clip_t0 = 0.0
        self._attempts: dict[int, int] = {}
        self._queue: list[tuple[str, int]] = []  # (label, ticks) of the outputs being run
        self._index = 0
        self._elapsed = 0
        #: Every ``start`` received, as (time, state index or None, labels): what a test can assert on.
        self.starts: list[tuple[float, int | None, tuple[str, ...]]] = []

    # -- building -----------------------------------------------------------------------------------------

    @classmethod
    def nominal(
        cls,
        machine: Machine,
        *,
        scripts: Mapping[int, Sequence[Sequence[Segment]]] | None = None,
        initial: RelationsLike | None = None,
        durations: float | Mapping[str, float] = DEFAULT_DURATION,
        failing: Mapping[str, str] | None = None,
        short: Mapping[str, str] | None = None,
        dt: float = DEFAULT_DT,
        names: Mapping[str, str] | None = None,
    ) -> ScriptedWorld:
        """A world that follows the SEC: when Y(i) finishes, the relations become column i+1.

        ``scripts`` replaces the nominal script of the states it names (a fault, a stall, a retry).
        """
        cols = machine.columns
        nominal = {
            i: [[(duration_of(machine.outputs[i], durations, dt), cols[i]), (0.0, cols[i + 1])]]
            for i in range(machine.last)
        }
        return cls(
            scripts={**nominal, **(scripts or {})},
            initial=initial if initial is not None else cols[0],
            durations=durations,
            failing=failing,
            short=short,
            dt=dt,
            names=names,
        )

    @classmethod
    def replay(
        cls,
        machine: Machine,
        order: Sequence[int] | None = None,
        *,
        durations: float | Mapping[str, float] = DEFAULT_DURATION,
        dt: float = DEFAULT_DT,
    ) -> ScriptedWorld:
        """A timeline that shows the SEC's columns one after the other (in ``order``, default as written).

        Each column stays for as long as its state's outputs take plus a margin for the debounce, so
        replaying the columns in their own order runs the machine to its final state.
        """
        order = range(machine.n_states) if order is None else order
        margin = (machine.debounce + 2) * dt
        timeline = [
            (duration_of(machine.outputs[i], durations, dt) + margin, machine.columns[c])
            for i, c in enumerate(order)
        ]
        return cls(timeline=timeline, durations=durations, dt=dt)

    # -- the World protocol ---------------------------------------------------------------------------------

    @property
    def time(self) -> float:
        return self._ticks * self._dt

    @property
    def dt(self) -> float:
        return self._dt

    @property
    def done(self) -> bool:
        return self._index >= len(self._queue)

    def sense(self) -> Relations:
        t = self.time
        if self._timeline is not None:
            return self._timeline.at(t)
        if self._clip is not None:
            self._shown = self._clip.at(t - self._clip_t0)
        if self._shown is None:
            raise SecrunError(
                "a per-state ScriptedWorld needs `initial` relations (or use ScriptedWorld.nominal)"
            )
        return self._shown

    @property
    def names(self) -> Mapping[str, str]:
        return self._names

    def start(self, outputs: Sequence[Primitive], state: int | None = None) -> None:
        outputs = tuple(outputs)
        self._queue = [(p.label, _ticks(p, self._durations, self._dt)) for p in outputs]
        self._index = 0
        self._elapsed = 0
        self.starts.append((self.time, state, tuple(label for label, _ in self._queue)))
        if state is None or self._timeline is not None:
            return
        self.sense()  # freeze what the previous script showed, for states without a script
        attempt = self._attempts.get(state, 0)
        self._attempts[state] = attempt + 1
        clips = self._scripts.get(state)
        self._clip = clips[min(attempt, len(clips) - 1)] if clips else None
        self._clip_t0 = self.time

    def step(self) -> Progress:
        self._ticks += 1
        if self._index < len(self._queue):
            label, ticks = self._queue[self._index]
            if self._elapsed == 0 and label in self._failing:
                raise PrimitiveError(label, self._failing[label])
            self._elapsed += 1
            if self._elapsed >= ticks:
                self._elapsed = 0
                if label in self._short:
                    self._index = len(self._queue)  # what follows would build on what did not happen
                    return Progress(None, self._index, Shortfall(label, self._short[label]))
                self._index += 1
        running = self._queue[self._index][0] if self._index < len(self._queue) else None
        return Progress(running, self._index)
