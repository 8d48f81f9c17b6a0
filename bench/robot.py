"""Per-call cost of the robot layer (Pinocchio, mink IK, controller) beside bare ``mj_step`` of its scene.

Usage: ``python bench/robot.py [--rounds 7] [--robot NAME]`` (a folder of robots/; default the default robot)

Every operation is timed in the same run, in interleaved rounds (so a noisy neighbour on the shared cores
hits all of them alike); the table gives the median over rounds of the mean per call, and its ratio to one
``mj_step``. A control tick is 20 physics steps (CONTROL_PERIOD), so an operation run once per tick costs
ratio/20 of the physics it drives.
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

from secrun.sim import IK, Controller, Robot, load_scene, tcp_down
from secrun.spec.robot import DEFAULT_ROBOT, RobotDescription, load_robot, robot_names


def _per_call_us(operation: Callable[[], object], calls: int) -> float:
    start = time.perf_counter()
    for _ in range(calls):
        operation()
    return (time.perf_counter() - start) / calls * 1e6


def _operations(description: RobotDescription) -> dict[str, tuple[Callable[[], object], int]]:
    """Each row: (a call, how many calls per round)."""
    model, data = load_scene(robot=description)
    robot = Robot(model, description)
    workspace = description.workspace
    controller = Controller(robot, data)  # ctrl now holds home, so the bare steps below stay at home
    kin = robot.kinematics
    ik = IK(robot)
    q = robot.full_q(data)
    rng = np.random.default_rng(0)
    targets = [
        np.array(
            [rng.uniform(*workspace.x), rng.uniform(*workspace.y), rng.uniform(0.05, workspace.max_height)]
        )
        for _ in range(16)
    ]
    rot = tcp_down()
    near = ik.tcp_pose(robot.home)[0] + [0.01, 0.01, -0.01]
    cycle = iter(range(1 << 62))

    def fk_and_jacobian() -> None:
        kin.tcp_pose(q)
        kin.tcp_jacobian(q)

    return {
        "mj_step (the robot's scene, holding home)": (lambda: mujoco.mj_step(model, data), 2000),
        "Pinocchio FK (Kinematics.tcp_pose)": (lambda: kin.tcp_pose(q), 2000),
        "Pinocchio FK + Jacobian (tcp_pose + tcp_jacobian)": (fk_and_jacobian, 2000),
        "Pinocchio gravity (Kinematics.gravity)": (lambda: kin.gravity(q), 2000),
        "Controller.update (g(q) -> ctrl)": (controller.update, 2000),
        "mink IK.step (one differential step, daqp)": (
            lambda: ik.step(robot.home, near, rot, controller.control_period),
            300,
        ),
        "mink IK.solve (home -> random workspace target)": (
            lambda: ik.solve(targets[next(cycle) % len(targets)], rot),
            32,
        ),
        f"Controller.tick (update + {controller.steps_per_tick} mj_step)": (controller.tick, 200),
    }


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rounds", type=int, default=7)
    parser.add_argument("--robot", choices=robot_names(), default=DEFAULT_ROBOT)
    args = parser.parse_args(argv)
    description = load_robot(args.robot)
    operations = _operations(description)
    samples: dict[str, list[float]] = {name: [] for name in operations}
    for operation, _ in operations.values():
        _per_call_us(operation, 20)  # warm up caches and lazily built QP structures
    for _ in range(args.rounds):
        for name, (operation, calls) in operations.items():
            samples[name].append(_per_call_us(operation, calls))
    medians = {name: statistics.median(s) for name, s in samples.items()}
    baseline = medians["mj_step (the robot's scene, holding home)"]
    table = Table(title=f"robot layer, per call ({args.rounds} rounds, median; {description.name})")
    table.add_column("operation")
    table.add_column("µs / call", justify="right")
    table.add_column("spread (min-max)", justify="right")
    table.add_column("× mj_step", justify="right")
    for name, median in medians.items():
        spread = f"{min(samples[name]):.1f}-{max(samples[name]):.1f}"
        table.add_row(name, f"{median:.1f}", spread, f"{median / baseline:.2f}")
    Console(width=120).print(table)


if __name__ == "__main__":
    main()
