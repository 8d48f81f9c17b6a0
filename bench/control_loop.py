"""What the whole runtime costs beside bare physics, for put_on in its default scene (issue 5).

Measured side by side in one run, repetitions interleaved so machine noise hits both alike:

* runtime: ``execute`` of put_on's machine in the settled scene — sensing, monitor, primitives (ruckig,
  mink IK), the controller's gravity feed-forward and the physics;
* traced: the same, writing the JSONL trace (format v2: a snapshot of every object's pose, the wrench and
  every pair's relation at each change and at 20 Hz; the relations of every pair judged before each tick);
* bare, same motion: ``mj_step`` of the very same model from the very same settled state, with the ``ctrl``
  the runtime sent replayed tick by tick (recorded in the same run): MuJoCo is deterministic, so it is the
  same physics — the same motion, contacts and solver iterations — without anything secrun adds. This is
  the baseline of the ratio (the target is runtime ≤ 1.3× it on every robot).
* bare, held still: the same number of ``mj_step`` with constant ``ctrl`` (the robot holds its settled pose).
  It is cheaper than the motion itself (a resting scene's warm-started solver needs no iteration), so its
  ratio also counts the physics of moving; printed beside, for comparison with earlier runs.

Then a row per robot (``robots/*/``): put_on's default scene run by each, the runtime against bare
``mj_step`` of the same motion, paired as above; where the runtime's time goes (one instrumented run); and
the whole-process time of ``secrun actions/put_on.yaml --scene`` beside ``python -c "import mujoco,
pinocchio, mink"``.

    python bench/control_loop.py [--repeat 7]
"""

from __future__ import annotations

import argparse
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import mujoco
import numpy as np
from rich.console import Console
from rich.table import Table

from secrun.fsm import compile_action, execute
from secrun.paths import ACTIONS
from secrun.report.trace import TraceWriter
from secrun.runs.action import default_scene_path, prepare
from secrun.sim.world import MujocoWorld
from secrun.spec import load_action
from secrun.spec.robot import DEFAULT_ROBOT, robot_names
from secrun.spec.scene import load_scene_file

ACTION = ACTIONS / "put_on.yaml"


def _runtime(
    action,
    scene,
    machine,
    trace: Path | None = None,
    ctrls: list[np.ndarray] | None = None,  # noqa: ANN001
) -> tuple[float, int, MujocoWorld]:
    """Wall time and physics steps of one execution; ``ctrls`` (if given) collects the ctrl of every tick."""
    world = prepare(action, scene)
    if ctrls is not None:
        ctl, step = world.controller, world.controller.step

        def recording_step(n: int | None = None) -> None:
            ctrls.append(ctl.data.ctrl.copy())
            step(n)

        ctl.step = recording_step
    steps0 = world.data.time
    began = time.perf_counter()
    if trace is None:
        outcome = execute(machine, world)
    else:
        with TraceWriter(trace, world) as writer:
            outcome = execute(machine, world, hooks=[writer])
    wall = time.perf_counter() - began
    if not outcome.success:
        sys.exit(f"put_on failed in its default scene: {outcome.failure.sentence}")
    steps = round((world.data.time - steps0) / world.model.opt.timestep)
    return wall, steps, world


def _bare(action, scene, steps: int) -> float:  # noqa: ANN001
    """``mj_step`` holding the settled pose (constant ctrl) for ``steps`` steps."""
    world = prepare(action, scene)  # the same model, settled to the same state as the runtime started from
    began = time.perf_counter()
    mujoco.mj_step(world.model, world.data, nstep=steps)
    return time.perf_counter() - began


def _replayed(action, scene, ctrls: list[np.ndarray], steps_per_tick: int) -> tuple[float, np.ndarray]:  # noqa: ANN001
    """``mj_step`` of the runtime's own motion: its ctrl replayed tick by tick. Wall time, and the final
    ``qpos`` (the runtime's own, to the last digit: MuJoCo is deterministic)."""
    world = prepare(action, scene)
    model, data = world.model, world.data
    began = time.perf_counter()
    for ctrl in ctrls:
        data.ctrl[:] = ctrl
        mujoco.mj_step(model, data, nstep=steps_per_tick)
    wall = time.perf_counter() - began
    return wall, data.qpos.copy()


def _instrumented(action, scene, machine) -> dict[str, float]:  # noqa: ANN001
    """Seconds spent in each part of the loop (wrapping adds a little overhead to each part). Parts whose
    name starts with "of which" are inside the part above them, not beside it."""
    world = prepare(action, scene)
    spent = {
        "physics (mj_step)": 0.0,
        "gravity feed-forward": 0.0,
        "sensing": 0.0,
        "  of which ray casts (every 5th tick)": 0.0,
        "primitives (per tick)": 0.0,
        "  of which IK steps (mink QP)": 0.0,
        "primitive starts (planning)": 0.0,
    }
    ctl = world.controller

    def timed(name: str, fn):  # noqa: ANN001, ANN202
        def wrapper(*args, **kwargs):  # noqa: ANN002, ANN003, ANN202
            t = time.perf_counter()
            try:
                return fn(*args, **kwargs)
            finally:
                spent[name] += time.perf_counter() - t

        return wrapper

    ctl.step = timed("physics (mj_step)", ctl.step)
    ctl.update = timed("gravity feed-forward", ctl.update)
    world.sensing.sense = timed("sensing", world.sensing.sense)
    visibility = world.sensing.visibility
    visibility.recast = timed("  of which ray casts (every 5th tick)", visibility.recast)
    ik = world.ctx.ik
    ik.step = timed("  of which IK steps (mink QP)", ik.step)
    build_running = timed("primitive starts (planning)", world._start_next)

    def start_next() -> None:
        build_running()
        prim = world._running
        if prim is not None:
            prim.step = timed("primitives (per tick)", prim.step)

    world._start_next = start_next
    began = time.perf_counter()
    execute(machine, world)
    total = time.perf_counter() - began
    beside = sum(v for k, v in spent.items() if not k.startswith("  of which"))
    spent["monitor + executor + rest"] = total - beside
    spent["total"] = total
    return spent


def _process(argv: list[str]) -> float:
    began = time.perf_counter()
    subprocess.run(argv, check=True, capture_output=True)
    return time.perf_counter() - began


def main() -> None:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("--repeat", type=int, default=7)
    args = parser.parse_args()
    action, scene = load_action(ACTION), load_scene_file(default_scene_path(ACTION))
    machine = compile_action(action, source=ACTION)
    _runtime(action, scene, machine)  # warm-up: imports, caches, JIT-free but page-cache-full
    runs, traced, replays, bares, trace_ratios = [], [], [], [], []
    steps, drift = 0, 0.0
    trace = Path(tempfile.mkdtemp()) / "put_on.jsonl"
    for _ in range(args.repeat):
        ctrls: list[np.ndarray] = []
        wall, steps, world = _runtime(action, scene, machine, ctrls=ctrls)
        with_trace, _, _ = _runtime(action, scene, machine, trace)
        replay, qpos = _replayed(action, scene, ctrls, world.controller.steps_per_tick)
        drift = max(drift, float(np.abs(qpos - world.data.qpos).max()))
        runs.append(wall)
        traced.append(with_trace)
        replays.append(replay)
        bares.append(_bare(action, scene, steps))
        trace_ratios.append(with_trace / wall)
    sim_seconds = steps * 0.001
    console = Console(width=120)  # the tables are read whole, in a terminal or a note
    table = Table(title=f"put_on, default scene: {sim_seconds:.2f} s simulated, {steps} physics steps")
    for col in ("loop", "wall ms / sim s (median)", "spread", "× bare, same motion", "× bare, held still"):
        table.add_column(col, justify="right" if col != "loop" else "left")
    table.add_column("real-time factor", justify="right")
    rows = (
        ("bare mj_step, the same motion", replays),
        ("bare mj_step, held still", bares),
        ("secrun runtime", runs),
        ("secrun runtime + trace", traced),
    )
    for name, values in rows:
        per = [v / sim_seconds * 1e3 for v in values]
        med = statistics.median(per)
        # Paired: each repetition's runtime against that repetition's baselines, then the median.
        same = statistics.median(v / r for v, r in zip(values, replays, strict=True))
        still = statistics.median(v / b for v, b in zip(values, bares, strict=True))
        table.add_row(
            name,
            f"{med:.1f}",
            f"{min(per):.1f}–{max(per):.1f}",
            f"{same:.2f}",
            f"{still:.2f}",
            f"{1e3 / med:.1f}×",
        )
    console.print(table)
    console.print(
        f"the replay ends {drift:.1e} rad/m from the runtime's final qpos (0: the very same physics)"
    )
    ratio = statistics.median(r / b for r, b in zip(runs, replays, strict=True))
    console.print(
        f"ratio runtime / bare mj_step of the same motion (median of {args.repeat} paired runs): "
        f"[bold]{ratio:.2f}×[/]"
    )
    console.print(
        f"ratio traced / untraced runtime (median of {args.repeat} paired runs): "
        f"[bold]{statistics.median(trace_ratios):.2f}×[/] ({trace.stat().st_size / 1e3:.0f} kB of trace)"
    )

    per_robot = Table(title=f"put_on, default scene, by each robot (median of {args.repeat} paired runs)")
    for col in ("robot", "sim s", "runtime ms / sim s", "bare ms / sim s", "× bare, same motion"):
        per_robot.add_column(col, justify="left" if col == "robot" else "right")
    for name in robot_names():
        if name == DEFAULT_ROBOT:
            robot_runs, robot_replays, robot_steps = runs, replays, steps
        else:
            robot_scene = scene.run_by(name)
            _runtime(action, robot_scene, machine)  # warm-up
            robot_runs, robot_replays = [], []
            for _ in range(args.repeat):
                ctrls = []
                wall, robot_steps, world = _runtime(action, robot_scene, machine, ctrls=ctrls)
                replay, _ = _replayed(action, robot_scene, ctrls, world.controller.steps_per_tick)
                robot_runs.append(wall)
                robot_replays.append(replay)
        seconds = robot_steps * 0.001
        per_robot.add_row(
            name,
            f"{seconds:.2f}",
            f"{statistics.median(robot_runs) / seconds * 1e3:.1f}",
            f"{statistics.median(robot_replays) / seconds * 1e3:.1f}",
            f"{statistics.median(r / b for r, b in zip(robot_runs, robot_replays, strict=True)):.2f}",
        )
    console.print(per_robot)

    spent = _instrumented(action, scene, machine)
    where = Table(title="where the runtime's time goes (one instrumented run)")
    where.add_column("part")
    where.add_column("µs per physics step", justify="right")
    where.add_column("share", justify="right")
    for name, seconds in spent.items():
        where.add_row(name, f"{seconds / steps * 1e6:.1f}", f"{seconds / spent['total']:.0%}")
    console.print(where)

    exe = str(Path(sys.executable).with_name("secrun"))
    secrun = [exe, str(ACTION), "--scene"]
    imports = [sys.executable, "-c", "import mujoco, pinocchio, mink"]
    procs, imps = [], []
    for _ in range(3):
        procs.append(_process(secrun))
        imps.append(_process(imports))
    whole = Table(title="whole process (median of 3)")
    whole.add_column("command")
    whole.add_column("wall s", justify="right")
    whole.add_column("× imports", justify="right")
    whole.add_row('python -c "import mujoco, pinocchio, mink"', f"{statistics.median(imps):.2f}", "1.00")
    whole.add_row(
        "secrun actions/put_on.yaml --scene",
        f"{statistics.median(procs):.2f}",
        f"{statistics.median(procs) / statistics.median(imps):.2f}",
    )
    console.print(whole)


if __name__ == "__main__":
    main()
