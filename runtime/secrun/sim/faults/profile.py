"""The timing of a nominal run: when each state began and ended, which primitives ran in it, and when the
tool was highest; and the scene at each moment a fault can set in (a state's entry, a primitive's start):
what touches what, what moves with what. The generated suite (:mod:`secrun.sim.faults.suite`) times its
faults from it, so each lands where it is meant to (in the middle of its state, as the approach that makes
a contact begins, while a carried object is highest), and predicts from the scene what a fault that moves
objects changes (:mod:`secrun.sim.faults.effects`). Runs with one seed are deterministic, so a faulted run
follows the nominal one exactly up to the fault's onset.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

from secrun.fsm import Event, EventKind, Execution, Hook, Outcome
from secrun.sim.faults.effects import SceneFacts, sense_facts
from secrun.sim.primitives import held_object
from secrun.spec import Role


@dataclass
class StateTiming:
    """One state of the nominal run.

    Attributes:
        entry: when it was entered [s]. exit: when the machine left it, or the run ended [s].
        starts: (index in the state's outputs, label, time) of every primitive that started in it.
        producer: the index of the primitive running when the machine left it (what made the change).
        peak: when the tool's working point was highest during the state, over open table if it ever was
            (an object dropped there falls free) [s].
        scenes: the scene as it was entered (key None) and as each of its primitives first started (key:
            the primitive's index in the state's outputs).
    """

    entry: float
    exit: float | None = None
    starts: list[tuple[int, str, float]] = field(default_factory=list)
    producer: int | None = None
    peak: float | None = None
    scenes: dict[int | None, SceneFacts] = field(default_factory=dict)
    _peak_z: float = -1e9

    @property
    def duration(self) -> float:
        return (self.exit if self.exit is not None else self.entry) - self.entry

    def start_of(self, index: int) -> float | None:
        return next((t for i, _, t in self.starts if i == index), None)


class ProfileRecorder(Hook):
    """Records a nominal run's timing as it runs: pass it as a hook, then :meth:`profile` after the run."""

    def __init__(self) -> None:
        self.states: dict[int, StateTiming] = {}
        self._ex: Execution | None = None
        self._running: int | None = None

    def on_start(self, execution: Execution) -> None:
        self._ex = execution

    def on_state(self, index: int, name: str, attempt: int) -> None:
        assert self._ex is not None
        now = self._ex.time
        for state in self.states.values():
            if state.exit is None:
                state.exit, state.producer = now, self._running
        timing = self.states.setdefault(index, StateTiming(now))
        timing.scenes.setdefault(None, sense_facts(self._world))

    @property
    def _world(self) -> Any:
        assert self._ex is not None
        return getattr(self._ex.world, "inner", self._ex.world)

    def on_event(self, event: Event) -> None:
        if event.kind is EventKind.PRIMITIVE_START:
            self._running = event.data.get("index")
            state = self.states.get(self._ex.state) if self._ex is not None else None
            if state is not None:
                state.starts.append((self._running, event.data.get("primitive", ""), event.time))
                if self._running is not None:
                    state.scenes.setdefault(self._running, sense_facts(self._world))
        elif event.kind is EventKind.PRIMITIVE_END:
            self._running = None

    def after_tick(self) -> None:
        assert self._ex is not None
        world = self._world
        state = self.states.get(self._ex.state)
        if state is not None and state.exit is None:
            point = world.sensing.working_point(world.data)
            # Over another object, a dropped object lands on it: the peak wanted is over open table.
            z = float(point[2]) - (1.0 if _over_an_object(world, point) else 0.0)
            if z > state._peak_z:
                state._peak_z, state.peak = z, self._ex.time

    def on_end(self, outcome: Outcome) -> None:
        for state in self.states.values():
            if state.exit is None:
                state.exit, state.producer = outcome.time, self._running


def _over_an_object(world: Any, point: np.ndarray) -> bool:
    """Whether ``point`` lies over an object the hand does not hold (within its footprint, grown by what
    the hand holds)."""
    held = held_object(world.ctx)
    reach = held.half_size[:2].max() if held is not None else 0.0
    for role, obj in world.built.objects.items():
        if role in (Role.TOOL, Role.PLACE) or obj is held or not obj.geoms:
            continue
        lo, hi = obj.box(world.model, world.data)
        if (lo[:2] - reach <= point[:2]).all() and (point[:2] <= hi[:2] + reach).all():
            return True
    return False


@dataclass
class Profile:
    """A nominal run's timing, state by state (see the module docstring).

    Attributes:
        states: the timing of each state reached, by 0-based index.
        outcome: how the nominal run ended (the suite needs it to succeed).
        kinds: what each bound role's object is (``box``, ``cover``, ``content``, ``hand``, ...).
        movable: the roles whose objects have a free joint (can be knocked, moved, pinned).
        dt: the control tick [s].
    """

    states: dict[int, StateTiming]
    outcome: Outcome
    kinds: dict[str, str]
    movable: frozenset[str]
    dt: float

    def duration(self, state: int) -> float:
        timing = self.states.get(state)
        return timing.duration if timing is not None else 0.0

    @staticmethod
    def of_run(recorder: ProfileRecorder, world: Any, outcome: Outcome) -> Profile:
        """The profile ``recorder`` took of a run in ``world`` (a MujocoWorld) that ended in ``outcome``."""
        built = world.built
        kinds = {role.value: obj.kind for role, obj in built.objects.items()}
        movable = frozenset(
            role.value
            for role, obj in built.objects.items()
            if built.fixtures is not None and built.fixtures.can_pin(obj)
        )
        return Profile(recorder.states, outcome, kinds, movable, world.dt)


__all__ = ("Profile", "ProfileRecorder", "StateTiming")
