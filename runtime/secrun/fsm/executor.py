"""The executor: runs a machine in a world, one control tick at a time (docs/design.md §2, §4).

Each tick: ``world.sense()`` → the monitor debounces and checks the relations → f1 decides the state →
on entering a state, ``world.start(f2(state))`` → ``world.step()``. The lifecycle of one execution:

1. **Start.** The world holds still (``start(())``) until every watched relation has settled; the action
   starts only if they match S1, else it fails with a precondition failure once the settle window passes.
2. **Run.** In state i the world runs Y(i). A transition fires as soon as the debounced relations equal
   column i+1 on every watched row, cutting short whatever of Y(i) still runs (seed 002 eq. (1)).
   Constant violations and unexpected changes end the run at once. When Y(i) has finished and the settle
   window passes without reaching column i+1, Y(i) runs again up to ``retry`` times (seed 002 §III's
   correction), then the run fails with a postcondition failure. A state that lasts longer than its
   timeout (counted from entering it, retries included) fails with a timeout.
   A primitive that ends without doing its part (the world's :attr:`Progress.shortfall`: an ungrasp that
   cannot open the hand) ends Y(i) there, so the postcondition that follows names it as the root cause.
   A world that can tell where its moves take things (:class:`~secrun.fsm.world.Placing`) is asked at
   every transition whether the change happened where the running move was taking what it moves: a cup
   that touches the table 22 cm short of the goal is a ``misplaced`` failure, not the expected change.
3. **Finish.** Reaching the final state is success. With ``finish=True`` (the default) the outputs still
   running when it is reached (``move(home)`` after the ``ungrasp`` that made the transition) play to
   their end while the monitor keeps watching: undoing the final column then is still a failure, and so
   is an object no longer where a move put it (``misplaced``, from a :class:`Placing` world).

Hooks (:mod:`secrun.fsm.hooks`) see this lifecycle: S1 is entered at the start, before its precondition
is checked, so a fault at the very start breaks the precondition (a ``precondition`` failure), while one
a moment later breaks the chain.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

from secrun.exceptions import PrimitiveError
from secrun.fsm.events import Event, EventKind, Listener
from secrun.fsm.failure import Failure
from secrun.fsm.hooks import Hook, as_hooks
from secrun.fsm.machine import Machine
from secrun.fsm.monitor import Monitor
from secrun.fsm.world import Placing, Progress, Shortfall, World
from secrun.spec import RelationValue


@dataclass(frozen=True)
class Outcome:
    """How an execution ended.

    Attributes:
        success: True when the final state was reached (and, with ``finish``, its outputs ended cleanly).
        state: the name of the last state the machine was in.
        index: its 0-based index.
        failure: why it failed, or None on success.
        time: world time at the end [s].
        events: how many events were emitted.
        visited: the states entered, in order (a retried state appears once).
        retries: how many times a state's outputs were re-run.
    """

    success: bool
    state: str
    index: int
    failure: Failure | None
    time: float
    events: int
    visited: tuple[str, ...]
    retries: int = 0

    def as_dict(self) -> dict[str, Any]:
        return {
            "success": self.success,
            "state": self.state,
            "index": self.index,
            "failure": self.failure.as_dict() if self.failure else None,
            "time": self.time,
            "events": self.events,
            "visited": list(self.visited),
            "retries": self.retries,
        }


class _Run:
    """The state of one execution (an :class:`~secrun.fsm.hooks.Execution` for hooks); :func:`execute` is
    its only user."""

    def __init__(
        self,
        machine: Machine,
        world: World,
        hooks: tuple[Hook, ...],
        retry: int,
        max_time: float | None,
        names: Mapping[str, str] | None,
        finish: bool,
    ) -> None:
        self.machine, self.world, self.hooks = machine, world, hooks
        self.retry, self.finish = retry, finish
        # A world written before worlds named their roles has no ``names``: the role names then serve.
        self.monitor = Monitor(machine, {**(getattr(world, "names", None) or {}), **(names or {})})
        self.t0 = world.time
        self.deadline = self.t0 + max_time if max_time is not None else math.inf
        self.state = 0
        self.visited = [machine.states[0]]
        self.events = 0
        self.retries = 0
        self.raw: tuple[RelationValue, ...] | None = None
        self.primitive: str | None = None  # running now
        self.last_primitive: str | None = None  # the last one that ran in this state
        self.shortfall: Shortfall | None = None  # the one that fell short of its part in this state
        self.placing: Placing | None = world if isinstance(world, Placing) else None

    # -- what hooks read (secrun.fsm.hooks.Execution) -------------------------------------------------

    @property
    def time(self) -> float:
        return self.world.time

    @property
    def relations(self) -> tuple[RelationValue | None, ...]:
        return self.monitor.values

    def emit(self, kind: EventKind, data: dict[str, Any]) -> None:
        self.events += 1
        if self.hooks:
            event = Event(kind, self.world.time, self.machine.states[self.state], self.monitor.values, data)
            for hook in self.hooks:
                hook.on_event(event)

    # -- the loop's parts -----------------------------------------------------------------------------

    def enter(self, state: int, attempt: int = 0) -> None:
        """The machine is in ``state`` now: the hooks hear it before its outputs start."""
        self.state = state
        for hook in self.hooks:
            hook.on_state(state, self.machine.states[state], attempt)

    def sense(self) -> tuple[int, ...]:
        self.raw = raw = self.world.sense()
        changed = self.monitor.observe(raw)
        if changed:
            self.emit(EventKind.RELATIONS, {"rows": list(changed)})
        return changed

    def start(self, state: int) -> None:
        self.end_primitive()
        self.last_primitive = None
        self.shortfall = None
        self.world.start(self.machine.f2(state), state)

    def tick(self) -> Progress:
        """One world step between the hooks' before_tick and after_tick; returns the world's progress."""
        hooks = self.hooks
        for hook in hooks:
            hook.before_tick()
        progress = self.world.step()
        for hook in hooks:
            hook.after_tick()
        return progress

    def step(self) -> bool:
        """One world tick; True when the outputs of the last ``start`` have all finished."""
        progress = self.tick()
        if progress.shortfall is not None:
            self.shortfall = progress.shortfall
            self.end_primitive(progress.shortfall)
        if progress.primitive != self.primitive:
            self.end_primitive()
            if progress.primitive is not None:
                self.primitive = self.last_primitive = progress.primitive
                self.emit(
                    EventKind.PRIMITIVE_START, {"primitive": progress.primitive, "index": progress.index}
                )
        return progress.primitive is None

    def end_primitive(self, shortfall: Shortfall | None = None) -> None:
        if self.primitive is not None:
            data: dict[str, Any] = {"primitive": self.primitive}
            if shortfall is not None:
                data["shortfall"] = shortfall.reason
            self.emit(EventKind.PRIMITIVE_END, data)
            self.primitive = None

    def misplaced_change(self, state: int, nxt: int) -> Failure | None:
        """The transition from ``state`` to ``nxt`` is about to fire: did it happen where the running move
        was taking what it moves? (Only a :class:`Placing` world can tell.)"""
        if self.placing is None:
            return None
        columns = self.machine.columns
        rows = self.machine.changes(state) if nxt == state + 1 else ()
        changes = [(r, columns[state][r], columns[nxt][r]) for r in rows]
        misplacement = self.placing.judge_change(state, changes)
        if misplacement is None:
            return None
        return self.monitor.misplaced(state, self.world.time, misplacement, rows)

    def misplaced_at_end(self) -> Failure | None:
        """The run reached its final state: is everything its moves put somewhere still there?"""
        if self.placing is None:
            return None
        away = self.placing.judge_end()
        if not away:
            return None
        return self.monitor.misplaced(self.state, self.world.time, away[0])

    def outcome(self, failure: Failure | None) -> Outcome:
        self.end_primitive()
        if failure is not None:
            self.emit(EventKind.FAILURE, failure.as_dict())
        success = failure is None and self.state == self.machine.last
        result = Outcome(
            success,
            self.machine.states[self.state],
            self.state,
            failure,
            self.world.time,
            self.events + 1,
            tuple(self.visited),
            self.retries,
        )
        self.emit(EventKind.END, result.as_dict())
        for hook in self.hooks:
            hook.on_end(result)
        return result

    def precondition(self) -> Failure | None:
        """Hold still until the watched relations settle; None when they match S1."""
        machine, monitor, world = self.machine, self.monitor, self.world
        # Long enough for the debounce to settle, and for objects to come to rest (the settle window).
        window = max(machine.settle, (machine.debounce + 1) * world.dt)
        world.start((), None)
        while True:
            self.sense()
            if monitor.ready and machine.matches(0, monitor.values):
                return None
            if world.time - self.t0 >= window:
                return monitor.precondition(world.time)
            self.tick()

    def run(self) -> Outcome:
        machine, monitor, world = self.machine, self.monitor, self.world
        self.emit(EventKind.START, _start_data(machine))
        for hook in self.hooks:
            hook.on_start(self)
        self.enter(0)
        try:
            failure = self.precondition()
            if failure is None:
                failure = self.chain()
        except PrimitiveError as exc:
            failure = monitor.primitive_error(self.state, world.time, exc)
        return self.outcome(failure)

    def chain(self) -> Failure | None:
        machine, monitor, world = self.machine, self.monitor, self.world
        last, settle, timeouts = machine.last, machine.settle, machine.timeouts
        self.start(0)
        entered = world.time
        finished_at: float | None = None
        attempts = 0
        finishing = False
        while True:
            if self.sense():
                state = self.state
                failure = monitor.violation(state, world.time, self.primitive)
                if failure is not None:
                    return failure
                nxt = machine.f1(state, monitor.values)
                if nxt != state:
                    failure = self.misplaced_change(state, nxt)
                    if failure is not None:
                        return failure
                    self.emit(
                        EventKind.TRANSITION,
                        {
                            "from": machine.states[state],
                            "to": machine.states[nxt],
                            "rows": list(machine.changes(state)),
                        },
                    )
                    self.visited.append(machine.states[nxt])
                    self.enter(nxt)
                    entered, finished_at, attempts = world.time, None, 0
                    if nxt == last:
                        if not self.finish or self.primitive is None:
                            self.start(nxt)
                            return self.misplaced_at_end()
                        finishing = True
                    else:
                        self.start(nxt)
            now = world.time
            state = self.state
            if finished_at is not None and now - finished_at > settle:
                if attempts >= self.retry:
                    return monitor.postcondition(state, now, self.last_primitive, self.shortfall)
                attempts += 1
                self.retries += 1
                self.emit(EventKind.RETRY, {"attempt": attempts, "primitive": self.last_primitive})
                self.enter(state, attempts)
                self.start(state)
                finished_at = None
            if now - entered > timeouts[state]:
                return monitor.timeout(state, now, self.primitive, timeouts[state])
            if now >= self.deadline:
                return monitor.timeout(state, now, self.primitive, self.deadline - self.t0, " (max_time)")
            if self.step():
                if finishing:
                    return self.misplaced_at_end()
                if finished_at is None:
                    finished_at = world.time


def _start_data(machine: Machine) -> dict[str, Any]:
    """The START event's data: the action and its chain, so a trace can be read without the action file."""
    return {
        "action": machine.name,
        "states": list(machine.states),
        "columns": ["".join(v.value for v in column) for column in machine.columns],
        "types": [t.value for t in machine.types],
        "sensors": [s.value for s in machine.sensors],
    }


def execute(
    machine: Machine,
    world: World,
    *,
    listener: Listener | None = None,
    hooks: Sequence[Hook] = (),
    retry: int | None = None,
    max_time: float | None = None,
    names: Mapping[str, str] | None = None,
    finish: bool = True,
) -> Outcome:
    """Run ``machine`` in ``world`` until it reaches its final state or fails.

    Args:
        machine: the compiled action (:func:`secrun.fsm.compile_action`).
        world: anything with the :class:`secrun.fsm.World` protocol.
        listener: called with every :class:`Event`, in order (traces, live views).
        hooks: lifecycle participants (:class:`secrun.fsm.hooks.Hook`: fault injectors, viewers), called
            after the listener.
        retry: re-runs of a state's outputs after a postcondition failure; default the action's ``retry``.
        max_time: stop with a timeout after this much world time [s]; default no limit beyond the
            per-state timeouts.
        names: noun phrases for the roles in failure sentences, e.g. ``{"obj1": "the cup"}``, over the
            world's own ``names``.
        finish: let the outputs still running when the final state is reached play to their end.

    Returns:
        The outcome; a failure is a value, not an exception (only a world's own bugs raise).
    """
    run = _Run(
        machine,
        world,
        as_hooks(listener, hooks),
        machine.retry if retry is None else retry,
        max_time,
        names,
        finish,
    )
    return run.run()
