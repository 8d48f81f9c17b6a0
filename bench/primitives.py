"""Cost of the simulated primitives against bare ``mj_step`` of the very same model, measured side by side.

For each workload the primitives run on the controller's tick loop (``run_primitives``), then the same
scene, freshly built, is stepped bare (``mj_step`` with constant ctrl) for the same number of physics steps.
Each row is the median of ``--repeats`` interleaved runs. Also printed: the share of the wall time spent in
the differential IK (mink), the one Python cost that scales with the tick rate.

    python bench/primitives.py [--repeats 5]
"""

from __future__ import annotations

import argparse
import statistics
import time
from collections.abc import Callable
from dataclasses import dataclass

import mujoco
import numpy as np

from secrun.paths import ACTIONS, SCENES
from secrun.sim.controller import CONTROL_PERIOD
from secrun.sim.primitives import PrimitiveContext, SimPrimitive, build, run_primitives, tracking
from secrun.sim.scene import build_scene, settle
from secrun.spec import Action, Move, Position, load_action, load_scene_file, primitive_of


@dataclass
class Sample:
    wall: float  # [s]
    sim: float  # [s]
    steps: int
    ik: float  # wall time inside IK.step [s]
    physics: float  # wall time inside the controller's mj_step calls [s]
    bare: float  # wall time of the same steps of bare mj_step [s]


class TimedIK:
    """Wraps the IK to add up the wall time of its differential steps."""

    def __init__(self, ik: object) -> None:
        self._ik = ik
        self.seconds = 0.0

    def step(self, *args: object) -> np.ndarray:
        t = time.perf_counter()
        try:
            return self._ik.step(*args)  # type: ignore[attr-defined]
        finally:
            self.seconds += time.perf_counter() - t

    def __getattr__(self, name: str) -> object:
        return getattr(self._ik, name)


def whole_action(action: Action) -> Callable[[PrimitiveContext], list[list[SimPrimitive]]]:
    def plan(ctx: PrimitiveContext) -> list[list[SimPrimitive]]:
        return [[build(primitive_of(item), ctx) for item in items] for items in action.states.values()]

    return plan


def line_moves(ctx: PrimitiveContext) -> list[list[SimPrimitive]]:
    targets = [Position(over="obj1", height=0.10), "home", Position(over="obj2", height=0.10), "home"]
    return [[build(Move(to=t), ctx) for t in targets]]


Plan = Callable[[PrimitiveContext], list[list[SimPrimitive]]]


def measure(name: str, plan: Plan, ik_period: float) -> Sample:
    tracking.PATH_IK_PERIOD = ik_period  # the one knob compared here: time between IK waypoints of a move
    action = load_action(ACTIONS / f"{name}.yaml")
    scene = load_scene_file(SCENES / f"{name}.yaml")
    built = build_scene(scene, action)
    ctx = PrimitiveContext.for_scene(built, settle(built), action)
    timed = TimedIK(ctx.ik)
    ctx.ik = timed
    physics = [0.0]
    step = ctx.controller.step

    def timed_step(n: int | None = None) -> None:
        t = time.perf_counter()
        step(n)
        physics[0] += time.perf_counter() - t

    ctx.controller.step = timed_step  # type: ignore[method-assign]
    t0, steps0 = ctx.data.time, 0
    start = time.perf_counter()
    sim = 0.0
    for prims in plan(ctx):
        sim += run_primitives(prims, ctx.controller, 120.0)
    wall = time.perf_counter() - start
    steps = round((ctx.data.time - t0) / ctx.model.opt.timestep) + steps0
    bare_built = build_scene(scene, action)
    settle(bare_built)
    start = time.perf_counter()
    mujoco.mj_step(bare_built.model, bare_built.data, nstep=steps)
    bare = time.perf_counter() - start
    return Sample(wall, sim, steps, timed.seconds, physics[0], bare)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=5)
    args = parser.parse_args()
    default = tracking.PATH_IK_PERIOD
    tick = CONTROL_PERIOD

    def hz(period: float) -> str:
        return f"IK {1 / (tracking.ticks_per(period, tick) * tick):.0f} Hz"

    # workload -> (scene, plan, time between IK waypoints of a move [s])
    workloads: dict[str, tuple[str, Plan, float]] = {
        f"4 line moves, {hz(tick)} (every tick)": ("put_on", line_moves, tick),
        f"4 line moves, {hz(default)} (default)": ("put_on", line_moves, default),
        f"4 line moves, {hz(2 * default)}": ("put_on", line_moves, 2 * default),
        "put_on, every state's outputs": (
            "put_on",
            whole_action(load_action(ACTIONS / "put_on.yaml")),
            default,
        ),
        "stir (circle x3, DMP)": ("stir", whole_action(load_action(ACTIONS / "stir.yaml")), default),
        "cut (exert + saw)": ("cut", whole_action(load_action(ACTIONS / "cut.yaml")), default),
        "poke (guarded exert)": ("poke", whole_action(load_action(ACTIONS / "poke.yaml")), default),
    }
    samples: dict[str, list[Sample]] = {key: [] for key in workloads}
    for _ in range(args.repeats):
        for key, (scene, plan, ik_period) in workloads.items():
            samples[key].append(measure(scene, plan, ik_period))
    tracking.PATH_IK_PERIOD = default
    print(f"median of {args.repeats} interleaved runs; bare = mj_step of the same model at rest, same steps")
    print("task physics = the mj_step calls inside the run; python = everything else (IK, primitives, g(q))")
    header = (
        f"{'workload':36} {'sim s':>6} {'ticks/s':>8} {'bare':>6} {'run':>6} {'x bare':>7} "
        f"{'physics':>8} {'python':>7} {'IK':>6} {'RTF':>6}"
    )
    print(f"{'':36} {'':>6} {'':>8} {'ms per simulated s':>13} {'':>7} {'x bare':>24}")
    print(header)
    print("-" * len(header))
    for key, runs in samples.items():
        sim = runs[0].sim

        def median(value: Callable[[Sample], float], runs: list[Sample] = runs) -> float:
            return statistics.median(value(r) for r in runs)

        wall, bare = median(lambda r: r.wall), median(lambda r: r.bare)
        print(
            f"{key:36} {sim:6.2f} {sim / tick / wall:8.0f} {1e3 * bare / sim:6.1f} {1e3 * wall / sim:6.1f} "
            f"{median(lambda r: r.wall / r.bare):7.2f} {median(lambda r: r.physics / r.bare):8.2f} "
            f"{median(lambda r: (r.wall - r.physics) / r.bare):7.2f} {median(lambda r: r.ik / r.bare):6.2f} "
            f"{sim / wall:6.1f}"
        )


if __name__ == "__main__":
    main()
