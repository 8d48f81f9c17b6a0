"""Seed 000's trajectory descriptor d3: DMP weights keep a stroke's shape whatever its place and pace, and
tell a sawing stroke from a chopping one (eq. (5), the cosine of the weights).

The strokes are real paths, sampled as a trace samples the tool (20 Hz): a saw (four 3 cm strokes back and
forth along x, sinking 1 cm into the cucumber) and a chop (5 cm straight down and back up), each with the
knife's orientation held. Measured here (asserted with margins below):

| compared | cosine |
|---|---|
| a saw against itself shifted, twice as slow, twice as fast, half as large again | 1.000 |
| a chop against itself so | ≥ 0.9999 (0.999 made in 0.3 s: 7 samples) |
| saw against chop | -0.04 |
| saw made vertical (back and forth along the chop's axis) against chop | -0.19 |
| cut's sawing segment against chop's strike, from MuJoCo runs (tests/sec/test_encoder.py) | 0.11 |
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
import pytest

from secrun.exceptions import ChainError
from secrun.sec.trajectory import (
    KERNELS,
    SAME_TRAJECTORY,
    Trajectory,
    cosine,
    fit_trajectory,
    rotation_vectors,
)

#: Snapshots per second, as a trace records the tool.
RATE = 20.0
#: The knife's orientation, edge down (w, x, y, z): a half turn about y.
KNIFE_DOWN = (0.0, 0.0, 1.0, 0.0)


def _min_jerk(s: np.ndarray) -> np.ndarray:
    return 10 * s**3 - 15 * s**4 + 6 * s**5


def _sampled(duration: float, shape: Callable[[np.ndarray], np.ndarray], at: tuple[float, float, float]):
    """``shape`` (offsets [m] at phases in [0, 1]) sampled at RATE over ``duration`` [s], at ``at``."""
    times = np.arange(0.0, duration + 1e-9, 1.0 / RATE)
    if times[-1] < duration:
        times = np.append(times, duration)
    positions = np.asarray(at) + shape(_min_jerk(times / duration))
    poses = np.hstack([positions, np.tile(KNIFE_DOWN, (len(times), 1))])
    return times, poses


def saw(duration=4.0, stroke=0.03, repetitions=4, at=(0.55, 0.0, 0.05), axis=0):
    """Back and forth ``repetitions`` times along ``axis`` by ``stroke`` [m], sinking 1 cm as it cuts."""

    def shape(phase: np.ndarray) -> np.ndarray:
        out = np.zeros((len(phase), 3))
        out[:, axis] += 0.5 * stroke * np.sin(2 * np.pi * repetitions * phase)
        out[:, 2] += -0.01 * stroke / 0.03 * phase if axis != 2 else 0.0
        return out

    return _sampled(duration, shape, at)


def chop(duration=1.0, depth=0.05, at=(0.55, 0.0, 0.08)):
    """Straight down by ``depth`` [m] and back up."""

    def shape(phase: np.ndarray) -> np.ndarray:
        out = np.zeros((len(phase), 3))
        out[:, 2] = -0.5 * depth * (1 - np.cos(2 * np.pi * phase))
        return out

    return _sampled(duration, shape, at)


def _fit(path) -> Trajectory:
    return fit_trajectory(*path)


VARIANTS = {
    "shifted": {"at": (0.35, -0.2, 0.15)},
    "twice as slow": {"duration": 2.0},
    "twice as fast": {"duration": 0.5},
    "larger": {},
}


@pytest.mark.parametrize("variant", sorted(VARIANTS))
def test_a_saw_keeps_its_weights_wherever_and_however_fast_it_is_made(variant: str) -> None:
    base = _fit(saw())
    change = dict(VARIANTS[variant])
    if "duration" in change:
        change["duration"] *= 4.0  # the saw's own 4 s
    if variant == "larger":
        change["stroke"] = 0.045
    assert base.cosine(_fit(saw(**change))) >= 0.99


@pytest.mark.parametrize("variant", sorted(VARIANTS))
def test_a_chop_keeps_its_weights_wherever_and_however_fast_it_is_made(variant: str) -> None:
    change = dict(VARIANTS[variant])
    if variant == "larger":
        change["depth"] = 0.08
    assert _fit(chop()).cosine(_fit(chop(**change))) >= 0.99


def test_a_chop_made_in_a_third_of_a_second_still_fits_from_seven_samples() -> None:
    assert _fit(chop()).cosine(_fit(chop(duration=0.3))) >= 0.99


def test_sawing_and_chopping_strokes_differ() -> None:
    sawing, chopping = _fit(saw()), _fit(chop())
    assert sawing.cosine(chopping) < 0.2
    assert sawing.cosine(chopping) < SAME_TRAJECTORY
    # Not only the direction: back and forth along the chop's own axis is still another shape.
    assert _fit(saw(axis=2)).cosine(chopping) < 0.5


def test_the_weights_are_six_dimensions_of_kernels_and_say_where_the_stroke_went() -> None:
    times, poses = chop(duration=1.0)
    trajectory = fit_trajectory(times, poses)
    assert np.shape(trajectory.weights) == (6, KERNELS)
    assert trajectory.duration == pytest.approx(1.0)
    assert trajectory.start[:3] == pytest.approx(poses[0, :3])
    assert trajectory.goal[:3] == pytest.approx(poses[-1, :3], abs=1e-9)
    # The knife edge down: a half turn about y from the world's axes.
    assert trajectory.start[3:] == pytest.approx((0.0, np.pi, 0.0))
    assert Trajectory.from_dict(trajectory.as_dict()).cosine(trajectory) == pytest.approx(1.0)


def test_a_turn_of_the_tool_is_part_of_the_movement() -> None:
    times = np.linspace(0.0, 1.0, 21)
    angle = 0.5 * _min_jerk(times)
    turning = np.stack([np.full_like(times, 0.5), np.zeros_like(times), np.zeros_like(times)], axis=1)
    quaternions = np.stack(
        [np.cos(angle / 2), np.zeros_like(times), np.zeros_like(times), np.sin(angle / 2)], 1
    )
    assert rotation_vectors(quaternions)[-1] == pytest.approx((0.0, 0.0, 0.5))
    trajectory = fit_trajectory(times, np.hstack([turning, quaternions]))
    weights = np.asarray(trajectory.weights)
    assert np.abs(weights[5]).max() > 0 and np.abs(weights[:5]).max() < 1e-9


def test_a_still_tool_moves_like_a_still_tool_and_unlike_a_moving_one() -> None:
    times = np.linspace(0.0, 1.0, 11)
    still = fit_trajectory(times, np.tile([0.5, 0.0, 0.1], (11, 1)))
    assert cosine(still.vector, still.vector) == 1.0
    assert still.cosine(_fit(chop())) == 0.0


@pytest.mark.parametrize(
    ("times", "poses", "match"),
    [
        ([0.0], [[0.0, 0.0, 0.0]], "two different times"),
        ([0.0, 0.0], [[0.0, 0.0, 0.0], [0.1, 0.0, 0.0]], "two different times"),
        ([0.0, 1.0], [[0.0, 0.0], [1.0, 0.0]], "one pose"),
        ([0.0, 1.0, 2.0], [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0]], "one pose"),
    ],
)
def test_a_trajectory_needs_poses_at_two_times(times, poses, match: str) -> None:
    with pytest.raises(ChainError, match=match):
        fit_trajectory(times, poses)
