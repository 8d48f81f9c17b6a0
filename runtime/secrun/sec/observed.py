"""The chain a stream of sensed relations shows: key frames found by debouncing, as seeds 000 and 001 do.

A trace reader gives :func:`observe` its samples, each ``(time, {pair: value})``: the relations seen at
that time [s]. A sample need not name every pair: one it leaves out keeps the value it last had, so a
stream that records only changes (plus a snapshot now and then) reads the same as a full one. A pair not
yet seen is A (absent), as an object that has not appeared is in seed 000's chains.

A row's value changes once the new raw value has been seen on ``debounce`` consecutive samples, as the
executor's monitor debounces (flicker shorter than that never shows); the first value a pair reports in the
first sample is taken at once, since there is no earlier value to flicker against. Every change of a
row's value starts a new column, so the chain is already in compressed form (no two equal consecutive
columns); rows that never change are kept, and ``observed.sec.compressed(drop_static=True)`` drops them.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping, Sequence
from typing import NamedTuple

from secrun.exceptions import ChainError
from secrun.sec.chain import VALUES, Label, Sec
from secrun.sec.pair import Pair
from secrun.spec import RelationValue

Sample = tuple[float, Mapping[Label, RelationValue | str]]


class Observed(NamedTuple):
    """An observed chain and when each of its columns began.

    Attributes:
        sec: the chain, rows in the order the pairs were first seen (or as asked).
        times: per column, the time of the first sample of the change that started it [s] (for the first
            column, the first sample's time): where seed 000's descriptors of each event are taken.
    """

    sec: Sec
    times: tuple[float, ...]


def _value(raw: RelationValue | str, pair: Pair, time: float) -> str:
    try:
        return RelationValue(raw).value
    except ValueError:
        raise ChainError(
            f"at t={time} s, {pair} is {raw!r}; a relation is one of {', '.join(VALUES)}"
        ) from None


def observe(
    samples: Iterable[Sample], *, debounce: int = 1, pairs: Sequence[Label] = (), name: str = ""
) -> Observed:
    """The chain the samples show, with the time each column began.

    Args:
        samples: ``(time [s], {pair: value})`` in time order; a pair is ``"cup-table"``, a tuple or a
            Pair, a value N, T or A (a RelationValue or its letter).
        debounce: consecutive samples a new value must be seen on before it counts (≥ 1).
        pairs: the rows, in this order, from the start (A until seen); pairs not listed are added as
            they appear.
        name: the chain's name.

    Raises:
        ChainError: no samples, times that go back, a value that is not N, T or A, ``debounce`` < 1.
    """
    if debounce < 1:
        raise ChainError(f"debounce is a number of samples, at least 1, not {debounce}")
    order = [Pair.parse(p) for p in pairs]
    raw: dict[Pair, str] = dict.fromkeys(order, "A")  # the value each pair shows now
    value: dict[Pair, str] = dict(raw)  # the debounced value
    streak: dict[Pair, int] = dict.fromkeys(order, 0)  # samples the raw value has held, differing from it
    columns: list[dict[Pair, str]] = []
    times: list[float] = []
    recent: list[float] = []  # the times of the last `debounce` samples
    for time, seen in samples:
        if recent and time < recent[-1]:
            raise ChainError(f"sample times must not go back: t={time} s after t={recent[-1]} s")
        recent = [*recent, time][-debounce:]
        for label, shown in seen.items():
            pair = Pair.parse(label)
            if pair not in raw:
                order.append(pair)
                raw[pair] = value[pair] = "A"
                streak[pair] = 0
            letter = _value(shown, pair, time)
            if letter != raw[pair]:  # a new raw value: its streak starts again
                raw[pair], streak[pair] = letter, 0
            if not columns:
                value[pair] = raw[pair]
        changed = False
        for pair in order:
            streak[pair] = streak[pair] + 1 if raw[pair] != value[pair] else 0
            if streak[pair] >= debounce:
                value[pair], streak[pair], changed = raw[pair], 0, True
        if not columns:
            columns.append(dict(value))
            times.append(time)
        elif changed:
            columns.append(dict(value))
            times.append(recent[0])
    if not columns:
        raise ChainError("no samples: an observed chain needs at least one")
    cells = ([column.get(p, "A") for p in order] for column in columns)
    return Observed(Sec.from_columns(order, cells, name=name), tuple(times))


__all__ = ("Observed", "Sample", "observe")
