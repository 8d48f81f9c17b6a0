"""Shaped, repeatable paths (seed 002's trajectory parameters P = shape W, duration T, repetitions N) as DMPs.

A shape is one closed period (start = end) around a reference point. For the named shapes (circle, saw,
chop) a template period is written down, timed with a minimum-jerk phase so it starts and ends at rest, and
a movement_primitives ``DMP`` learns it (``imitate``); for ``shape: dmp`` the file gives the DMP's kernel
weights directly. The DMP is rolled out once (``open_loop``) at the control period, and that period is
repeated N times. The learnt weights are the seed's W, which traces can record as the descriptor.

Why a discrete DMP per period rather than a rhythmic one: movement_primitives has only discrete DMPs; with
start = goal the attractor term vanishes at both ends, so periods chain without a jump.
"""

from __future__ import annotations

import numpy as np
from movement_primitives.dmp import DMP

from secrun.sim.primitives.base import PrimitiveContext
from secrun.sim.primitives.positions import Target, held_tool
from secrun.spec import Motion, Move, Shape

#: Kernel weights per dimension of a learnt template DMP.
N_WEIGHTS = 30
#: Duration of one repetition when the file gives none [s].
DEFAULT_DURATION = 2.0
#: Shape sizes when the file gives none [m]: circle radius, saw stroke, chop depth.
DEFAULT_AMPLITUDE = {Shape.CIRCLE: 0.03, Shape.SAW: 0.06, Shape.CHOP: 0.05, Shape.DMP: 0.0}
#: A stirring circle keeps the held tool this far from the container's inner wall [m].
CONTAINER_MARGIN = 0.01


def _min_jerk(tau: np.ndarray) -> np.ndarray:
    return 10 * tau**3 - 15 * tau**4 + 6 * tau**5


def template(shape: Shape, amplitude: float, phase: np.ndarray) -> np.ndarray:
    """One period of a named shape as offsets [m] from its reference point, at phases ``phase`` in [0, 1].

    Args:
        shape: circle (horizontal, centred, starting on +x), saw (along world x, centred, starting at the
            centre), chop (straight down by the amplitude and back).
        amplitude: circle radius, saw stroke length, or chop depth [m].
        phase: the progress of each sample through the period.
    """
    angle = 2 * np.pi * phase
    zero = np.zeros_like(phase)
    if shape is Shape.CIRCLE:
        return amplitude * np.stack([np.cos(angle), np.sin(angle), zero], axis=1)
    if shape is Shape.SAW:
        return np.stack([0.5 * amplitude * np.sin(angle), zero, zero], axis=1)
    if shape is Shape.CHOP:
        return np.stack([zero, zero, -0.5 * amplitude * (1 - np.cos(angle))], axis=1)
    raise ValueError(f"shape {shape.value} has no template; it needs weights")


def period_dmp(
    shape: Shape,
    amplitude: float,
    duration: float,
    dt: float,
    weights: tuple[tuple[float, ...], ...] | None = None,
) -> DMP:
    """The DMP of one period, as offsets from the reference point (start = goal = the shape's start offset).

    Args:
        shape: the shape W.
        amplitude: its size [m] (ignored for ``dmp``).
        duration: T, one period [s].
        dt: the control period [s], the rollout's step.
        weights: ``dmp`` only: kernel weights, one row per world axis.
    """
    if shape is Shape.DMP:
        assert weights is not None, "spec validation requires weights for shape dmp"
        rows = np.asarray(weights, dtype=float)
        dmp = DMP(3, execution_time=duration, dt=dt, n_weights_per_dim=rows.shape[1])
        dmp.set_weights(rows.ravel())
        dmp.configure(start_y=np.zeros(3), goal_y=np.zeros(3))
        return dmp
    times = np.arange(0.0, duration + 0.5 * dt, dt)
    offsets = template(shape, amplitude, _min_jerk(times / duration))
    dmp = DMP(3, execution_time=duration, dt=dt, n_weights_per_dim=N_WEIGHTS)
    dmp.imitate(times, offsets)
    dmp.configure(start_y=offsets[0], goal_y=offsets[-1])
    return dmp


def rollout(dmp: DMP, repetitions: int) -> np.ndarray:
    """The DMP's path repeated: one sample per control period, the shared end/start samples once.

    A period must end where it starts so repetitions chain without a jump. A learnt template does to within
    a millimetre; free kernel weights need not (a forcing term still large near the end), so the endpoint
    miss is removed along the period with a minimum-jerk ramp: smooth, and zero at the start.
    """
    _, period = dmp.open_loop()
    ramp = _min_jerk(np.linspace(0.0, 1.0, len(period)))
    period = period - np.outer(ramp, period[-1] - period[0])
    return np.concatenate([period[:-1]] * repetitions + [period[-1:]])


def container_radius(target: Target, ctx: PrimitiveContext) -> float | None:
    """The inner radius [m] of the container the target lies in (the anchor's, or one around the point)."""
    if target.anchor is not None and target.anchor.inner_radius is not None:
        return target.anchor.inner_radius
    for obj in ctx.objects.values():
        if obj.inner_radius is None:
            continue
        if np.linalg.norm(obj.position(ctx.data)[:2] - target.pos[:2]) < obj.inner_radius:
            return obj.inner_radius
    return None


def shape_amplitude(shape: Shape, amplitude: float | None, target: Target, ctx: PrimitiveContext) -> float:
    """The size of the shape [m]: the file's, or for a circle the container's inner radius less the tool's
    half-width and a margin."""
    if amplitude is not None:
        return amplitude
    if shape is Shape.CIRCLE:
        radius = container_radius(target, ctx)
        if radius is not None:
            tool = held_tool(ctx)
            # the tool's horizontal half-diagonal: its corners, not its centre, must clear the wall
            reach = float(np.linalg.norm(tool.half_size[:2])) if tool is not None else 0.0
            return max(radius - reach - CONTAINER_MARGIN, 0.005)
    return DEFAULT_AMPLITUDE[shape]


def shape_path(spec: Move, target: Target, ctx: PrimitiveContext) -> np.ndarray:
    """The TCP path [m] of a shaped move: N periods of the shape around the target, one row per tick."""
    amplitude = shape_amplitude(spec.shape, spec.amplitude, target, ctx)
    duration = spec.duration or DEFAULT_DURATION
    dmp = period_dmp(spec.shape, amplitude, duration, ctx.dt, spec.weights)
    return target.pos + rollout(dmp, spec.repetitions)


def motion_offsets(motion: Motion, duration: float, dt: float) -> np.ndarray:
    """An exert's free-direction motion: offsets [m] over ``duration``, its repetitions filling it."""
    if motion.shape is Shape.LINE or (motion.amplitude == 0.0 and motion.shape is not Shape.DMP):
        return np.zeros((1, 3))
    dmp = period_dmp(motion.shape, motion.amplitude, duration / motion.repetitions, dt, motion.weights)
    return rollout(dmp, motion.repetitions)
