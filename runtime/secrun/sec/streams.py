"""Who does what in a fragment, and which manipulations may run side by side in it (seed 001 §III-F).

The **primary** object of a fragment is the segment the manipulator touches longest in it (the knife of a
cut); the **secondary** objects are the segments whose relation with the primary changes in it (the
cucumber). A manipulation has one secondary object of its own, so several may mean parallel streams (a
bucket taken down off another while it uncovers an apple) or a manipulation that moves the primary between
two things (off the table onto a bucket): each way of sharing the secondaries out into streams
(:func:`stream_hypotheses`: every partition of the set, each stream the manipulator, the primary and its
part) is a hypothesis, and the parser keeps the one whose streams are recognised best on average.

A primary the manipulator holds from the first touch to the release may be a tool (the knife held by the
hand): then each hypothesis is tried a second time with the primary as the stream's manipulator and the
hand left out, since a library's cut is the knife against the cucumber, not the hand grasping the knife.
"""

from __future__ import annotations

from collections.abc import Iterator, Sequence
from dataclasses import dataclass

from secrun.sec.chain import Sec
from secrun.sec.decompose import Fragment
from secrun.sec.long_chain import LongChain

#: Secondary objects beyond this many are not shared out every way (Bell numbers grow fast): the one-
#: stream hypothesis and one stream per secondary are still tried.
MAX_PARTITIONED = 6


@dataclass(frozen=True)
class Stream:
    """One manipulation hypothesised in a fragment.

    Attributes:
        manipulator: the segment acting: the fragment's manipulator, or the primary itself when it is
            taken for a held tool.
        primary: the fragment's primary object.
        secondary: the segments the primary interacts with in this stream.
        sec: the rows among these segments over the fragment's columns, compressed.
    """

    manipulator: str
    primary: str
    secondary: tuple[str, ...]
    sec: Sec

    @property
    def segments(self) -> tuple[str, ...]:
        return tuple(dict.fromkeys((self.manipulator, self.primary, *self.secondary)))

    @property
    def held_tool(self) -> bool:
        """True when the primary is taken for a tool the manipulator holds (it acts in the stream)."""
        return self.manipulator == self.primary


def _span(chain: LongChain, fragment: Fragment) -> Sec:
    columns = range(fragment.first, fragment.last + 1)
    rows = tuple("".join(r[j] for j in columns) for r in chain.sec.rows)
    return Sec(chain.sec.pairs, rows, chain.sec.dont_care)


def primary_object(chain: LongChain, fragment: Fragment, manipulator: str) -> str:
    """Of the segments whose ``[N, T, ..., T, N]`` blocks with the manipulator made the fragment, the one it
    touches for the longest time in it (ties: the lower id). A thing held all along (the hand a knife
    acts from) made no block and is no candidate."""
    durations = chain.durations()[fragment.first : fragment.last + 1]
    span = _span(chain, fragment)
    held: dict[str, float] = {}
    for pair, row in zip(span.pairs, span.rows, strict=True):
        if manipulator in (pair.first, pair.second):
            other = pair.second if pair.first == manipulator else pair.first
            if other in fragment.touched:
                held[other] = float(sum(d for d, v in zip(durations, row, strict=True) if v == "T"))
    return max(sorted(held, key=_number), key=lambda s: held[s])


def secondary_objects(
    chain: LongChain, fragment: Fragment, manipulator: str, primary: str
) -> tuple[str, ...]:
    """The segments (not the manipulator) whose relation with the primary changes in the fragment."""
    span = _span(chain, fragment)
    found = []
    for pair, row in zip(span.pairs, span.rows, strict=True):
        if primary in (pair.first, pair.second) and len(set(row)) > 1:
            other = pair.second if pair.first == primary else pair.first
            if other != manipulator:
                found.append(other)
    return tuple(sorted(found, key=_number))


def holds_throughout(chain: LongChain, fragment: Fragment, manipulator: str, primary: str) -> bool:
    """Whether the manipulator touches the primary on every column between its first touch and release."""
    span = _span(chain, fragment).select([(manipulator, primary)])
    return bool(span.rows) and set(span.rows[0][1:-1]) == {"T"}


def partitions(items: Sequence[str]) -> Iterator[list[tuple[str, ...]]]:
    """Every way of sharing ``items`` out into non-empty groups (order within and among groups fixed)."""
    if not items:
        yield []
        return
    first, rest = items[0], items[1:]
    for smaller in partitions(rest):
        yield [(first,), *smaller]
        for k in range(len(smaller)):
            yield [*smaller[:k], (first, *smaller[k]), *smaller[k + 1 :]]


def stream_chain(chain: LongChain, fragment: Fragment, segments: Sequence[str]) -> Sec:
    """The rows among ``segments`` (the stream's manipulator first) over the fragment's columns,
    consecutive equal columns merged. A row of the manipulator with a thing it never touches is left out:
    the hand does nothing to the apple a cover hides, though the row shows the apple vanish (an action
    file has such rows dont_care)."""
    wanted, actor = set(segments), segments[0]
    span = _span(chain, fragment)
    rows = [
        p
        for p, r in zip(span.pairs, span.rows, strict=True)
        if p.first in wanted and p.second in wanted and (actor not in (p.first, p.second) or "T" in r)
    ]
    return span.select(rows).compressed()


def stream_hypotheses(chain: LongChain, fragment: Fragment, manipulator: str) -> list[list[Stream]]:
    """Every hypothesis of the fragment's streams (module docstring), the one-stream hypothesis first."""
    primary = primary_object(chain, fragment, manipulator)
    secondary = secondary_objects(chain, fragment, manipulator, primary)
    if len(secondary) <= MAX_PARTITIONED:
        shares = sorted(partitions(secondary), key=len)
    else:
        shares = [[secondary], [(s,) for s in secondary]]
    actors = [manipulator]
    if secondary and holds_throughout(chain, fragment, manipulator, primary):
        actors.append(primary)
    hypotheses = []
    for actor in actors:
        for share in shares:
            groups = share or [()]
            hypotheses.append(
                [
                    Stream(
                        actor,
                        primary,
                        group,
                        stream_chain(chain, fragment, [*dict.fromkeys((actor, primary)), *group]),
                    )
                    for group in groups
                ]
            )
    return hypotheses


def _number(segment: str) -> int:
    return int(segment) if segment.isdigit() else 0


__all__ = (
    "MAX_PARTITIONED",
    "Stream",
    "holds_throughout",
    "partitions",
    "primary_object",
    "secondary_objects",
    "stream_chain",
    "stream_hypotheses",
)
