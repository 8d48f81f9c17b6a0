"""Seed 000's trajectory descriptor d3: the tool's movement between two events, as the weights of a DMP.

A segment of the tool's path (positions, and orientations when known) is fitted by a movement_primitives
``DMP`` (Ijspeert et al. 2013) whose forcing term is a weighted sum of :data:`KERNELS` Gaussian kernels per
dimension; the weights ``w`` are the movement's *shape*, compared by their cosine (seed 000 eq. (5)).
Six dimensions, as the seed's ``w_1..6``: x, y, z [m] and the rotation vector of the orientation relative
to the segment's start [rad]. What the weights are invariant to:

- **start and goal shifts**: the forcing term sees only differences to the goal (``g - y``), so the same
  stroke made elsewhere has the same weights; a stroke made larger (start and goal further apart, the
  same shape) has proportional weights, the same cosine.
- **time scaling**: the DMP's time constant τ is the segment's duration and the kernels are spread over
  its phase, so the same stroke made slower or faster has the same weights (τ²ÿ and τẏ do not change).

How a segment is fitted, and why: the samples (a trace has a snapshot at 20 Hz and at every relation
change, so unevenly spaced) go through a natural cubic spline onto :data:`SAMPLES` evenly spaced times,
then ``DMP.imitate`` with a small ridge term (:data:`RIDGE`). The forcing term is the path's second
derivative, so it amplifies what the samples cannot resolve: without the ridge, a 0.5 s stroke seen at
20 Hz (11 samples) fits 15 kernels with noise and its cosine to the same stroke made in 1 s falls to 0.6;
with it, above 0.99 (tests/sec/test_trajectory.py). The ridge shrinks every weight in the same proportion,
whatever the stroke's size, so the cosine does not see it.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
from movement_primitives.dmp import DMP

from secrun.exceptions import ChainError

#: Kernels per dimension (seed 000: "about 5-20"); enough for four saw strokes in one segment.
KERNELS = 15
#: Evenly spaced samples the segment is resampled to before fitting.
SAMPLES = 100
#: Ridge coefficient of the weight regression (module docstring: why).
RIDGE = 0.01
#: The dimensions of a trajectory: position [m], rotation vector from the start orientation [rad].
DIMENSIONS = ("x", "y", "z", "rx", "ry", "rz")
#: τ_d for trajectories: two segments whose weights have at least this cosine are the same movement.
SAME_TRAJECTORY = 0.9
#: Weight vectors shorter than this are a tool that did not move (their cosine is not a shape's).
STILL = 1e-6


def _spline(times: np.ndarray, values: np.ndarray, at: np.ndarray) -> np.ndarray:
    """The natural cubic spline through ``(times, values)`` (rows per time) evaluated at ``at``."""
    n = len(times)
    if n < 3:
        return np.stack([np.interp(at, times, v) for v in values.T], axis=1)
    h = np.diff(times)
    system = np.zeros((n, n))
    system[0, 0] = system[-1, -1] = 1.0  # natural: no curvature at either end
    rhs = np.zeros_like(values)
    inner = np.arange(1, n - 1)
    system[inner, inner - 1] = h[:-1]
    system[inner, inner] = 2 * (h[:-1] + h[1:])
    system[inner, inner + 1] = h[1:]
    slope = np.diff(values, axis=0) / h[:, None]
    rhs[1:-1] = 6 * (slope[1:] - slope[:-1])
    curvature = np.linalg.solve(system, rhs)
    k = np.clip(np.searchsorted(times, at, side="right") - 1, 0, n - 2)
    before, after, hk = (times[k + 1] - at)[:, None], (at - times[k])[:, None], h[k][:, None]
    return (
        (curvature[k] * before**3 + curvature[k + 1] * after**3) / (6 * hk)
        + (values[k] / hk - curvature[k] * hk / 6) * before
        + (values[k + 1] / hk - curvature[k + 1] * hk / 6) * after
    )


def rotation_vectors(quaternions: np.ndarray) -> np.ndarray:
    """Each orientation (w, x, y, z) as the rotation vector [rad] that takes the first one to it."""
    q = quaternions / np.linalg.norm(quaternions, axis=1, keepdims=True)
    w0, v0 = q[0, 0], -q[0, 1:]  # the first orientation's inverse
    w = w0 * q[:, 0] - q[:, 1:] @ v0
    v = w0 * q[:, 1:] + q[:, :1] * v0 + np.cross(v0, q[:, 1:])
    v = np.where(w[:, None] < 0, -v, v)  # the short way round
    norm = np.linalg.norm(v, axis=1)
    angle = 2 * np.arctan2(norm, np.abs(w))
    scale = np.divide(angle, norm, out=np.full_like(norm, 2.0), where=norm > 1e-12)
    return v * scale[:, None]


@dataclass(frozen=True)
class Trajectory:
    """d3 of seed 000: the DMP of the tool's movement over one segment.

    Attributes:
        start: where it began: x, y, z [m] and the rotation vector of the orientation [rad] (zeros when
            no orientation was given).
        goal: where it ended, the same way.
        duration: τ, the segment's duration [s].
        weights: the forcing-term weights, one row of :data:`KERNELS` per dimension (:data:`DIMENSIONS`).
    """

    start: tuple[float, ...]
    goal: tuple[float, ...]
    duration: float
    weights: tuple[tuple[float, ...], ...]

    @property
    def vector(self) -> np.ndarray:
        """The weights as one vector, ``w = [w_1^T, ..., w_6^T]^T`` of seed 000 eq. (5)."""
        return np.asarray(self.weights, dtype=float).ravel()

    def cosine(self, other: Trajectory) -> float:
        """How alike the two movements' shapes are: seed 000 eq. (5), in [-1, 1] (:func:`cosine`)."""
        return cosine(self.vector, other.vector)

    def as_dict(self) -> dict[str, Any]:
        """The trajectory as plain JSON values (the library memory's files)."""
        return {
            "start": [round(v, 6) for v in self.start],
            "goal": [round(v, 6) for v in self.goal],
            "duration": round(self.duration, 6),
            "weights": [[round(w, 6) for w in row] for row in self.weights],
        }

    @classmethod
    def from_dict(cls, data: Mapping[str, Any]) -> Trajectory:
        """The trajectory :meth:`as_dict` wrote."""
        return cls(
            tuple(float(v) for v in data["start"]),
            tuple(float(v) for v in data["goal"]),
            float(data["duration"]),
            tuple(tuple(float(w) for w in row) for row in data["weights"]),
        )


def cosine(first: np.ndarray, second: np.ndarray) -> float:
    """The cosine of the angle between two weight vectors (seed 000 eq. (5)).

    Two still tools (both vectors shorter than :data:`STILL`) move alike (1.0); a still one and a moving one
    do not (0.0).
    """
    a, b = np.linalg.norm(first), np.linalg.norm(second)
    if a < STILL or b < STILL:
        return 1.0 if a < STILL and b < STILL else 0.0
    return float(np.clip(first @ second / (a * b), -1.0, 1.0))


def fit_trajectory(times: Sequence[float], poses: Sequence[Sequence[float]]) -> Trajectory:
    """The DMP of a segment of the tool's path.

    Args:
        times: when each pose was seen [s], increasing (a repeated time is taken once).
        poses: per time, x, y, z [m], then optionally the orientation as a quaternion (w, x, y, z).

    Raises:
        ChainError: fewer than two distinct times, or poses of another length than 3 or 7.
    """
    t = np.asarray(times, dtype=float)
    p = np.asarray(poses, dtype=float)
    if p.ndim != 2 or p.shape[1] not in (3, 7) or len(p) != len(t):
        raise ChainError(
            f"a trajectory needs one pose (x, y, z[, qw, qx, qy, qz]) per time, not {p.shape} for {len(t)}"
        )
    t, first = np.unique(t, return_index=True)
    p = p[first]
    if len(t) < 2:
        raise ChainError("a trajectory needs poses at two different times at least")
    turn = rotation_vectors(p[:, 3:]) if p.shape[1] == 7 else np.zeros((len(t), 3))
    path = np.concatenate([p[:, :3], turn], axis=1)
    even = np.linspace(t[0], t[-1], SAMPLES)
    duration = float(t[-1] - t[0])
    dmp = DMP(len(DIMENSIONS), execution_time=duration, n_weights_per_dim=KERNELS)
    dmp.imitate(even - t[0], _spline(t, path, even), regularization_coefficient=RIDGE)
    weights = dmp.get_weights().reshape(len(DIMENSIONS), KERNELS)
    ends = np.zeros((2, 3))
    if p.shape[1] == 7:  # the orientations at both ends, from the identity
        ends = rotation_vectors(np.vstack([[1.0, 0.0, 0.0, 0.0], p[[0, -1], 3:]]))[1:]
    start = np.concatenate([p[0, :3], ends[0]])
    goal = np.concatenate([p[-1, :3], ends[1]])
    return Trajectory(
        tuple(float(v) for v in start),
        tuple(float(v) for v in goal),
        duration,
        tuple(tuple(float(w) for w in row) for row in weights),
    )


__all__ = ("DIMENSIONS", "KERNELS", "SAME_TRAJECTORY", "Trajectory", "cosine", "fit_trajectory")
