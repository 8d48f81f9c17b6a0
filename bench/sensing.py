"""What sensing costs beside bare physics, for every default scene (issue 5: "cheap per tick").

For each scene in actions/scenes/, settled at home, measured side by side in one run with batches
interleaved so machine noise hits both alike:

* ``sense()``: the six relations (contact sensors, distances where needed, ray casts every
  ``hidden_every``-th call: every 5th by default, 100 ms at the 20 ms tick);
* ``mj_step``: one physics step of the very same model and state.

A control tick is ``Controller.steps_per_tick`` physics steps (20 of 1 ms) and one ``sense()``, so the last
column, sense / tick physics = sense / (steps per tick × mj_step), is what sensing adds to the physics of a
run. One extra row puts the open hand around put_on's cup (the pads 2 mm from it: the exact-distance path),
and one row shows a ray check alone (``hidden_every=1``).

    python bench/sensing.py [--batch 200] [--repeat 15]
"""

from __future__ import annotations

import argparse
import statistics
import time
from collections.abc import Callable

import mujoco
import numpy as np
from rich.console import Console
from rich.table import Table

from secrun.paths import SCENES
from secrun.sim.ik import tcp_down
from secrun.sim.scene import BuiltScene, build_scene, scene_action, settle
from secrun.sim.sensing import Sensing
from secrun.spec import Role, load_scene_file


def _per_call(fn: Callable[[], object], batch: int) -> float:
    began = time.perf_counter()
    for _ in range(batch):
        fn()
    return (time.perf_counter() - began) / batch


def _side_by_side(
    sense: Callable[[], object], built: BuiltScene, batch: int, repeat: int
) -> tuple[float, float]:
    """Median seconds per sense() call and per mj_step, batches interleaved."""
    model, data = built.model, built.data
    state = np.empty(mujoco.mj_stateSize(model, mujoco.mjtState.mjSTATE_INTEGRATION))
    mujoco.mj_getState(model, data, state, mujoco.mjtState.mjSTATE_INTEGRATION)
    senses, steps = [], []
    for _ in range(repeat):
        senses.append(_per_call(sense, batch))
        steps.append(_per_call(lambda: mujoco.mj_step(model, data), batch))
        mujoco.mj_setState(model, data, state, mujoco.mjtState.mjSTATE_INTEGRATION)  # the same state again
        mujoco.mj_forward(model, data)
    return statistics.median(senses), statistics.median(steps)


def _around_cup(built: BuiltScene) -> int:
    """Move the open hand down around put_on's cup (pads not touching it), by IK and the controller.

    Returns:
        The controller's physics steps per tick.
    """
    controller = settle(built, duration=0.0)
    cup = built.objects[Role.OBJ1]
    at = cup.position(built.data)
    at[2] = cup.top_z(built.data) - 0.025
    q0 = controller.q_ref.copy()
    q1 = built.ik.solve(at, tcp_down(), q_init=q0)
    for i in range(1, 101):
        controller.set_reference(q0 + (0.5 - 0.5 * np.cos(np.pi * i / 100)) * (q1 - q0))
        controller.tick()
    controller.run(0.3)
    return controller.steps_per_tick


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--batch", type=int, default=200, help="calls per timed batch")
    parser.add_argument("--repeat", type=int, default=15, help="interleaved batches per figure (median)")
    args = parser.parse_args()
    table = Table(title="sense() beside mj_step, same model and state (medians)")
    columns = (
        "scene",
        "ncon",
        "sense µs",
        "mj_step µs",
        "sense / mj_step",
        "steps / tick",
        "sense / tick physics",
    )
    for column in columns:
        table.add_column(column, justify="left" if column == "scene" else "right")
    # (name, scene, sense, physics steps per control tick: the controller's, from the model's timestep)
    rows: list[tuple[str, BuiltScene, Callable[[], object], int]] = []
    for path in sorted(SCENES.glob("*.yaml")):
        scene = load_scene_file(path)
        built = build_scene(scene, scene_action(scene))
        steps = settle(built).steps_per_tick
        rows.append((path.stem, built, Sensing(built).sense, steps))
    scene = load_scene_file(SCENES / "put_on.yaml")
    built = build_scene(scene, scene_action(scene))
    settle(built)
    steps = _around_cup(built)
    rows.append(("put_on, open hand around the cup", built, Sensing(built).sense, steps))
    built = build_scene(scene, scene_action(scene))
    steps = settle(built).steps_per_tick
    rows.append(("put_on, ray check every call", built, Sensing(built, hidden_every=1).sense, steps))
    for name, built, sense, steps in rows:
        t_sense, t_step = _side_by_side(sense, built, args.batch, args.repeat)
        table.add_row(
            name,
            str(built.data.ncon),
            f"{t_sense * 1e6:.1f}",
            f"{t_step * 1e6:.1f}",
            f"{t_sense / t_step:.2f}",
            str(steps),
            f"{t_sense / (steps * t_step):.3f}",
        )
    Console().print(table)


if __name__ == "__main__":
    main()
