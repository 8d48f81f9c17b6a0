"""The lifecycle of one execution, for whatever watches or acts on it: fault injectors, viewers, recorders.

A :class:`Hook` is given to :func:`secrun.fsm.execute` (or ``secrun.runs.action.run_in_scene``); the executor
calls its methods in this order, and every method is a no-op by default, so a hook overrides only what it
needs (the lifecycle of dm_control's composer and of py_trees' behaviours)::

    on_start(execution)               once, after the START event, before anything is sensed
    on_state(index, name, attempt)    the machine enters a state: S1 at the start (before its precondition
                                      is checked), the target of every transition, and a state whose outputs
                                      are run again after a postcondition failure (attempt 1, 2, ...)
    before_tick() / after_tick()      around every ``world.step()``, the precondition's wait included
    on_event(event)                   every event, as a listener gets it (relations, transitions, faults, ...)
    on_end(outcome)                   once, after the END event

Everything a hook may read or do during the run is on the :class:`Execution` it is given at the start:
the machine, the world, the current state, the debounced and raw relations, and :meth:`Execution.emit`,
which puts an event of its own (a fault's onset) into the same stream the trace and the live view read.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import TYPE_CHECKING, Any, Protocol

from secrun.fsm.events import Event, EventKind, Listener
from secrun.fsm.machine import Machine
from secrun.fsm.world import World
from secrun.spec import RelationValue

if TYPE_CHECKING:
    from secrun.fsm.executor import Outcome


class Execution(Protocol):
    """What a hook sees of a running execution (the executor's run implements it)."""

    @property
    def machine(self) -> Machine:
        """The machine that runs."""
        ...

    @property
    def world(self) -> World:
        """The world it runs in."""
        ...

    @property
    def state(self) -> int:
        """The 0-based index of the current state."""
        ...

    @property
    def time(self) -> float:
        """World time [s]."""
        ...

    @property
    def relations(self) -> tuple[RelationValue | None, ...]:
        """The debounced relations R1..R6 (None where a row has not settled yet)."""
        ...

    @property
    def raw(self) -> tuple[RelationValue, ...] | None:
        """The last relations the world sensed, undebounced (None before the first sample)."""
        ...

    def emit(self, kind: EventKind, data: dict[str, Any]) -> None:
        """Adds an event to the run's stream (listeners, traces and every hook's ``on_event`` get it)."""
        ...


class Hook:
    """A participant in an execution's lifecycle; subclass and override what you need (all no-ops)."""

    def on_start(self, execution: Execution) -> None:
        """The execution began (its START event is out); keep ``execution`` to read it later."""

    def on_state(self, index: int, name: str, attempt: int) -> None:
        """The machine entered state ``index`` (``name``); ``attempt``: 0, then 1, 2, ... for each re-run."""

    def before_tick(self) -> None:
        """The world is about to advance one control tick."""

    def after_tick(self) -> None:
        """The world advanced one control tick."""

    def on_event(self, event: Event) -> None:
        """An event of the run, in order."""

    def on_end(self, outcome: Outcome) -> None:
        """The execution ended (its END event is out)."""


class ListenerHook(Hook):
    """A plain listener (a callable taking each event) as a hook."""

    def __init__(self, listener: Listener) -> None:
        self.listener = listener

    def on_event(self, event: Event) -> None:
        self.listener(event)


def as_hooks(listener: Listener | None, hooks: Sequence[Hook] = ()) -> tuple[Hook, ...]:
    """The listener (first, if any) and the hooks, as one tuple of hooks."""
    return ((ListenerHook(listener),) if listener is not None else ()) + tuple(hooks)


__all__ = ("Execution", "Hook", "ListenerHook", "as_hooks")
