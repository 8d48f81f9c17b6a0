"""Runs primitives one after another on the controller's tick loop (the world's inner loop, reusable)."""

from __future__ import annotations

from collections.abc import Callable, Iterable

from secrun.exceptions import PrimitiveError
from secrun.sim.primitives.base import SimPrimitive


def run_primitives(
    prims: Iterable[SimPrimitive],
    controller: object,
    max_time: float,
    on_tick: Callable[[SimPrimitive], None] | None = None,
) -> float:
    """Runs each primitive to the end: ``start``, ``step`` + ``controller.tick()`` until ``done``, ``stop``.

    Args:
        prims: the primitives, in order (each is started only when the previous one is done).
        controller: the :class:`~secrun.sim.controller.Controller` whose ``tick`` advances one control period.
        max_time: the longest simulated time for the whole list [s].
        on_tick: called after every tick with the running primitive (recording, tests).

    Returns:
        The simulated time the list took [s].

    Raises:
        PrimitiveError: a primitive failed, or the list did not finish within ``max_time``.
    """
    period: float = controller.control_period  # type: ignore[attr-defined]
    ticks, limit = 0, round(max_time / period)
    for prim in prims:
        prim.start()
        try:
            while not prim.done:
                if ticks >= limit:
                    raise PrimitiveError(
                        prim.label, f"did not finish within {max_time:g} s of simulated time"
                    )
                prim.step()
                controller.tick()  # type: ignore[attr-defined]
                ticks += 1
                if on_tick is not None:
                    on_tick(prim)
        finally:
            prim.stop()
    return ticks * period
