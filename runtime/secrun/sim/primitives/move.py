"""``move(p, P)``: the working point to a position along a straight line or a shaped, repeated path.

Design, for cost (the runtime must stay within 2× bare ``mj_step``; control_loop_prototype.md): the whole
Cartesian reference is planned at start, one sample per control tick (20 ms); differential IK (mink, with
joint position and velocity limits) solves it at waypoints every 40 ms and the joint reference of the
impedance controller is interpolated between them (:mod:`secrun.sim.primitives.tracking`). After the path,
IK runs only until the reference has converged on the target; a settled reference costs no QP at all.

- ``shape: line``: a jerk-limited straight line from ruckig (:class:`CartesianLine`), orientation
  interpolated.
- ``shape: circle | saw | chop | dmp``: a jerk-limited line to the shape's start point, then the shape's path
  from a DMP (:mod:`secrun.sim.primitives.shapes`) repeated N times, each repetition lasting T.

The target is checked with a full IK solve in :meth:`start`, so an unreachable target fails before motion.
"""

from __future__ import annotations

import numpy as np

from secrun.exceptions import PrimitiveError
from secrun.sim.primitives.base import PrimitiveContext, SimPrimitive
from secrun.sim.primitives.cartesian import CartesianLine, rotation_vector
from secrun.sim.primitives.positions import Target, resolve
from secrun.sim.primitives.shapes import shape_path
from secrun.sim.primitives.tracking import CartesianPath, JointReference, PathFollower
from secrun.spec import Move, Shape

#: The move is done when the measured TCP is this close to the target: position [m], angle [rad].
POSITION_TOLERANCE = 0.003
ANGLE_TOLERANCE = np.radians(3.0)
#: Once the reference has arrived, the longest wait for the TCP to get within tolerance [s] (then done anyway:
#: a blocked move is the monitor's to diagnose, not the primitive's).
SETTLE_TIMEOUT = 1.0
#: The joint reference counts as converged on the target when its TCP is this close: position [m].
REFERENCE_TOLERANCE = 2e-4
#: How many points of a shaped path are checked with a full IK solve before motion.
SHAPE_CHECKS = 8


def pose_error(pos: np.ndarray, rot: np.ndarray, target: Target) -> tuple[float, float]:
    """Position [m] and rotation angle [rad] between a pose and a target."""
    return float(np.linalg.norm(pos - target.pos)), float(np.linalg.norm(rotation_vector(rot.T @ target.rot)))


class MovePrimitive(SimPrimitive):
    """A running ``move``.

    Attributes:
        spec: the spec primitive. target: the resolved final TCP pose (after :meth:`start`).
        reference: the current Cartesian reference (position [m], rotation), for traces and tests.
    """

    def __init__(self, spec: Move, ctx: PrimitiveContext) -> None:
        super().__init__(ctx)
        self.spec = spec
        self.label = spec.label
        self.target: Target | None = None
        self.reference: tuple[np.ndarray, np.ndarray] | None = None
        self._reference: JointReference | None = None
        self._path: PathFollower | None = None
        self._settle = 0.0
        self._converged = False
        self._done = False

    def start(self) -> None:
        """Resolves the target, checks it (and a shaped path) with a full IK solve, and plans the reference.

        Raises:
            PrimitiveError: unknown position, unbound role, or an unreachable target (named, with residual).
        """
        ctx = self.ctx
        target = resolve(self.spec.to, ctx, self.label)
        self._reference = JointReference(ctx, self.label)
        self._check_reachable(target.pos, target.rot, target.what)
        start_pos, start_rot = self._reference.tcp_pose()
        speed = self.spec.speed
        if self.spec.shape is Shape.LINE:
            line = CartesianLine(start_pos, start_rot, target.pos, target.rot, ctx.dt, speed)
            path = CartesianPath(*line.samples())
            self.target = target
        else:
            points = shape_path(self.spec, target, ctx)
            for k in np.linspace(0, len(points) - 1, SHAPE_CHECKS).astype(int):
                self._check_reachable(
                    points[k], target.rot, f"{target.what}, {self.spec.shape.value} point {k}"
                )
            lead_in = CartesianLine(start_pos, start_rot, points[0], target.rot, ctx.dt, speed)
            shape = CartesianPath(points, np.broadcast_to(target.rot, (len(points), 3, 3)))
            path = CartesianPath(*lead_in.samples()).then(shape)
            self.target = Target(points[-1].copy(), target.rot, target.what, target.anchor)
        self._path = PathFollower(self._reference, path) if len(path) else None
        self.reference = (start_pos, start_rot)

    def _check_reachable(self, pos: np.ndarray, rot: np.ndarray, what: str) -> None:
        assert self._reference is not None
        try:
            self.ctx.ik.solve(pos, rot, q_init=self._reference.q, label=self.label)
        except PrimitiveError as err:
            reason = str(err).removeprefix(f"{err.primitive}: ")
            raise PrimitiveError(
                self.label, f"target {what} is unreachable: {reason}", target=err.target
            ) from err

    def step(self) -> None:
        """Advances the reference by one control tick and sets the controller's joint reference."""
        assert self.target is not None and self._reference is not None, "start() first"
        if self._path is not None and not self._path.finished:
            self.reference = self._path.step()
            return
        if not self._converged:
            self._reference.track(self.target.pos, self.target.rot)
            pos, _ = self._reference.tcp_pose()
            self._converged = float(np.linalg.norm(pos - self.target.pos)) < REFERENCE_TOLERANCE
            if self._converged:
                self._reference.hold()
        self.reference = (self.target.pos, self.target.rot)
        self._settle += self.ctx.dt
        dp, da = pose_error(*self.ctx.robot.tcp_pose(self.ctx.data), self.target)
        self._done = (dp < POSITION_TOLERANCE and da < ANGLE_TOLERANCE) or self._settle >= SETTLE_TIMEOUT

    def stop(self) -> None:
        """Ends with the reference at rest where it is (an interrupted motion stops, it does not jump)."""
        if self._reference is not None:
            self._reference.stop()

    @property
    def done(self) -> bool:
        return self._done
