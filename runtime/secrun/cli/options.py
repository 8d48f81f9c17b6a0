"""Option values shared by the commands: whole numbers in ASCII digits, each within its documented range.

``int()`` would take ``+3``, ``3_000``, `` 3 `` and other scripts' digits (``٣``); an option takes 0-9 only.
"""

from __future__ import annotations

import argparse
from collections.abc import Callable

from secrun.spec.robot import robot_names

#: ``--seed N``: the scene's randomised variant; numpy and MuJoCo take any 32-bit unsigned seed.
SEED_RANGE = (0, 2**32 - 1)
#: ``--retry N``: the bound an action file's own ``retry`` has (secrun.spec.Action).
RETRY_RANGE = (0, 10)
#: ``--jobs N``: worker processes.
JOBS_RANGE = (1, 64)
#: ``--fps N``: frames of a recording per second of sim time, at most one per 20 ms control tick.
FPS_RANGE = (1, 50)
DEFAULT_FPS = 25
#: ``--size WxH``: a recording's frame size [px]; H.264 takes even sizes only.
WIDTH_RANGE = (32, 3840)
HEIGHT_RANGE = (32, 2160)
DEFAULT_SIZE = (640, 480)
#: ``secrun batch --n N``: episodes of a batch.
EPISODES_RANGE = (1, 1_000_000)


def whole_number(what: str, low: int, high: int) -> Callable[[str], int]:
    """An argparse ``type`` that takes ``low``..``high`` written in ASCII digits; ``what``: "a seed"."""

    def parse(text: str) -> int:
        wanted = f"give {what}, {low} to {high}"
        if text.startswith("-") and text[1:].isascii() and text[1:].isdigit():
            raise argparse.ArgumentTypeError(f"{text} is negative; {wanted}")
        if not (text.isascii() and text.isdigit()):
            raise argparse.ArgumentTypeError(f"{text!r} is not a whole number; {wanted}")
        value = int(text)
        if not low <= value <= high:
            raise argparse.ArgumentTypeError(f"{value} is out of range; {wanted}")
        return value

    return parse


def number_in(what: str, low: float, high: float) -> Callable[[str], float]:
    """An argparse ``type`` that takes a real number from ``low`` to ``high``; ``what``: "a probability"."""

    def parse(text: str) -> float:
        wanted = f"give {what}, {low:g} to {high:g}"
        try:
            value = float(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{text!r} is not a number; {wanted}") from None
        if not low <= value <= high:  # NaN too
            raise argparse.ArgumentTypeError(f"{text} is out of range; {wanted}")
        return value

    return parse


seed = whole_number("a seed", *SEED_RANGE)
retry = whole_number("a number of re-runs", *RETRY_RANGE)
jobs = whole_number("a whole number of processes", *JOBS_RANGE)
episodes = whole_number("a number of episodes", *EPISODES_RANGE)
fps = whole_number("frames per second", *FPS_RANGE)
probability = number_in("a probability", 0.0, 1.0)
percentage = number_in("a percentage", 0.0, 100.0)


#: The engines (secrun.runs.engines.ENGINES), named here so that parsing the options loads no physics.
ENGINES = ("local", "dask")


def add_engine(parser: argparse.ArgumentParser, *, what: str) -> None:
    """``--jobs N``, ``--engine local|dask``, ``--address ADDR``: where ``what`` (episodes, cases) run."""
    parser.add_argument(
        "--jobs",
        type=jobs,
        default=1,
        help=f"worker processes, {JOBS_RANGE[0]} to {JOBS_RANGE[1]} (default 1)",
    )
    parser.add_argument("--engine", choices=ENGINES, default="local", help=f"where {what} run")
    parser.add_argument("--address", metavar="ADDR", help="the Dask scheduler (default: start a local one)")


def add_robot(parser: argparse.ArgumentParser) -> None:
    """``--robot NAME``: run by this robot instead of the one the scene names (every command that runs)."""
    names = robot_names()
    parser.add_argument(
        "--robot",
        choices=names,
        default=None,
        metavar="NAME",
        help=f"run by this robot instead of the one the scene names: {', '.join(names)}",
    )


def add_retry(parser: argparse.ArgumentParser) -> None:
    """``--retry N``: re-runs of a state after a postcondition failure (every command that runs)."""
    parser.add_argument(
        "--retry",
        type=retry,
        default=None,
        metavar="N",
        help=f"re-runs of a state after a postcondition failure, {RETRY_RANGE[0]} to {RETRY_RANGE[1]} "
        "(default: the action's own)",
    )


def add_scene_seed(parser: argparse.ArgumentParser) -> None:
    """``--seed N``: the scene's randomised variant (``secrun ACTION --scene``, ``secrun task``)."""
    parser.add_argument(
        "--seed",
        type=seed,
        default=None,
        help="run the scene's randomised variant N (poses and sizes drawn within its ranges), "
        f"{SEED_RANGE[0]} to {SEED_RANGE[1]}; same seed, same trace. Default: the nominal scene",
    )


def size(text: str) -> tuple[int, int]:
    """An argparse ``type`` for ``WxH`` (``640x480``): even widths and heights in ASCII digits, in range."""
    wanted = (
        f"give WxH in even pixels, width {WIDTH_RANGE[0]} to {WIDTH_RANGE[1]}, "
        f"height {HEIGHT_RANGE[0]} to {HEIGHT_RANGE[1]} (e.g. 640x480)"
    )
    parts = text.split("x")
    if len(parts) != 2 or not all(p.isascii() and p.isdigit() for p in parts):
        raise argparse.ArgumentTypeError(f"{text!r} is not a size; {wanted}")
    width, height = int(parts[0]), int(parts[1])
    in_range = WIDTH_RANGE[0] <= width <= WIDTH_RANGE[1] and HEIGHT_RANGE[0] <= height <= HEIGHT_RANGE[1]
    if not in_range or width % 2 or height % 2:
        problem = "odd" if in_range else "out of range"
        raise argparse.ArgumentTypeError(f"{width}x{height} is {problem}; {wanted}")
    return width, height
