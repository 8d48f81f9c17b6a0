"""What ``--record`` costs beside the plain run, for put_on in its default scene (issue 12).

Measured side by side in one run, repetitions interleaved so machine noise hits every variant alike: the
execution of put_on's machine in the settled scene, plain, and with a :class:`secrun.report.video.Recorder`
hook at a few sizes, rates and formats (time of the execution and of finishing the file; opening the
renderer, the GL context, is its own column). The ratio is recorded / plain of the same repetition.

    python bench/record.py [--repeat 3]
"""

from __future__ import annotations

import argparse
import statistics
import tempfile
import time
from pathlib import Path

# MuJoCo takes its OpenGL backend when it is imported: choose it first (EGL, else OSMesa).
from secrun.report.gl import choose_backend

BACKEND = choose_backend()

from rich.console import Console  # noqa: E402
from rich.table import Table  # noqa: E402

from secrun.fsm import compile_action, execute  # noqa: E402
from secrun.paths import ACTIONS  # noqa: E402
from secrun.report.video import Recorder  # noqa: E402
from secrun.runs.action import default_scene_path, prepare  # noqa: E402
from secrun.spec import load_action  # noqa: E402
from secrun.spec.scene import load_scene_file  # noqa: E402

ACTION = ACTIONS / "put_on.yaml"
#: (file suffix, fps, (width, height)) of each recorded variant.
VARIANTS = ((".mp4", 10, (320, 240)), (".gif", 10, (320, 240)), (".mp4", 25, (640, 480)))


def _run(action, scene, machine, video: Path | None = None, fps: int = 0, size=(0, 0)):  # noqa: ANN001, ANN202
    """(execution + file wall s, opening wall s, frames, sim s) of one run."""
    world = prepare(action, scene)
    opened = time.perf_counter()
    recorder = Recorder(world, video, machine, fps=fps, size=size) if video is not None else None
    began = time.perf_counter()
    if recorder is None:
        outcome = execute(machine, world)
    else:
        with recorder:
            outcome = execute(machine, world, hooks=[recorder])
    wall = time.perf_counter() - began
    if not outcome.success:
        raise SystemExit(f"put_on failed in its default scene: {outcome.failure}")
    return wall, began - opened, recorder.frames if recorder else 0, outcome.time


def main() -> None:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("--repeat", type=int, default=3)
    args = parser.parse_args()
    action, scene = load_action(ACTION), load_scene_file(default_scene_path(ACTION))
    machine = compile_action(action, source=ACTION)
    folder = Path(tempfile.mkdtemp())
    _run(action, scene, machine, folder / "warm.mp4", 10, (320, 240))  # warm-up: imports, caches, ffmpeg
    plain: list[float] = []
    recorded: dict[int, list[tuple[float, float, int]]] = {i: [] for i in range(len(VARIANTS))}
    ratios: dict[int, list[float]] = {i: [] for i in range(len(VARIANTS))}
    sim = 0.0
    for _ in range(args.repeat):
        base, _, _, sim = _run(action, scene, machine)
        plain.append(base)
        for i, (suffix, fps, size) in enumerate(VARIANTS):
            wall, opening, frames, _ = _run(action, scene, machine, folder / f"v{i}{suffix}", fps, size)
            recorded[i].append((wall, opening, frames))
            ratios[i].append(wall / base)
    console = Console()
    table = Table(
        title=f"put_on, default scene: {sim:.2f} s simulated; recording with {BACKEND} (median of "
        f"{args.repeat} paired runs)"
    )
    for col in ("run", "frames", "wall s", "ms / frame", "open s", "kB", "× plain"):
        table.add_column(col, justify="left" if col == "run" else "right")
    table.add_row("plain (no recording)", "–", f"{statistics.median(plain):.2f}", "–", "–", "–", "1.00")
    for i, (suffix, fps, (width, height)) in enumerate(VARIANTS):
        walls = [w for w, _, _ in recorded[i]]
        frames = recorded[i][0][2]
        extra_ms = (statistics.median(walls) - statistics.median(plain)) / frames * 1e3
        size_kb = (folder / f"v{i}{suffix}").stat().st_size / 1e3
        table.add_row(
            f"{suffix[1:]} {width}x{height} {fps} fps",
            str(frames),
            f"{statistics.median(walls):.2f}",
            f"{extra_ms:.1f}",
            f"{statistics.median(o for _, o, _ in recorded[i]):.2f}",
            f"{size_kb:.0f}",
            f"{statistics.median(ratios[i]):.2f}",
        )
    console.print(table)
    console.print("ms / frame: the recorded run's extra wall time per frame (render, overlay, encode)")


if __name__ == "__main__":
    main()
