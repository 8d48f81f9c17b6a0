"""``move(p, P)``: the working point to a position along a straight line or a shaped, repeated path.

One file, as every primitive: the file model :class:`Move` (``{move: above_obj1}``, ``{move: {over: obj1,
height: 0.1}}``, ``{move: {to: stir_point, shape: circle, repetitions: 3}}``) and its behaviour
:class:`MovePrimitive`, registered together.

Design, for cost (the runtime must stay within 1.3× bare ``mj_step``; bench/control_loop.py): the whole
Cartesian reference is planned at start, one sample per control tick (20 ms); differential IK (mink, with
joint position and velocity limits) solves it at waypoints every 80 ms and the joint reference of the
impedance controller is interpolated between them (:mod:`secrun.sim.primitives.tracking`). After the path,
IK runs only until the reference has converged on the target; a settled reference costs no QP at all.

- ``shape: line``: a jerk-limited straight line from ruckig (:mod:`secrun.sim.primitives.cartesian`),
  orientation interpolated; with ``transit: clear`` (the default) up, across and down instead when the
  straight line would sweep through something (:mod:`secrun.sim.primitives.transit`), one jerk-limited
  line per leg.
- ``shape: circle | saw | chop | dmp``: a jerk-limited line to the shape's start point, then the shape's path
  from a DMP (:mod:`secrun.sim.primitives.shapes`) repeated N times, each repetition lasting T.

The target is checked with a full IK solve in :meth:`start`, so an unreachable target fails before motion.

A move that puts something down is guarded: to an ``onto``, ``covering`` or ``inside`` position with an
object in the hand (``inside``: always), its last leg, if it goes down, stops where the wrist first feels
the environment push up by more than ``thresholds.force``: what it carries has met the place, the rim of a
box too narrow for it, or something in the way. Pressing on would squeeze the object up out of the pads.

A move may carry an object (the one the hand holds as it starts, not a held tool):
:meth:`MovePrimitive.destination` is where it goes (:mod:`secrun.sim.primitives.arrival`). A move
that ends without getting there says so in its ``shortfall``: it timed out farther than ARRIVAL_TOLERANCE
from its target, its guarded leg stopped with the carried object that far above where it should rest, or
a push that should bring an object to the goal (``behind ... toward: goal, arrived: true``) left it
farther than its placement tolerance from the goal.
"""

from __future__ import annotations

from enum import Enum
from typing import TYPE_CHECKING, Any, ClassVar

import numpy as np
from pydantic import Field, model_validator

from secrun.exceptions import PrimitiveError
from secrun.spec.positions import RELATIONS, Position
from secrun.spec.primitive import Behaviour, PrimitiveModel, lazy_import, register
from secrun.spec.vocabulary import Role

if TYPE_CHECKING:
    from secrun.sim.objects import SceneObject
    from secrun.sim.primitives import arrival, cartesian, positions, shapes, tracking, transit
    from secrun.sim.primitives.base import PrimitiveContext
    from secrun.sim.primitives.positions import Target
else:
    arrival = lazy_import("secrun.sim.primitives.arrival")
    cartesian = lazy_import("secrun.sim.primitives.cartesian")
    positions = lazy_import("secrun.sim.primitives.positions")
    shapes = lazy_import("secrun.sim.primitives.shapes")
    tracking = lazy_import("secrun.sim.primitives.tracking")
    transit = lazy_import("secrun.sim.primitives.transit")


class Shape(str, Enum):
    """The trajectory shape W of a move (seed 002: the DMP's kernel weights encode it)."""

    LINE = "line"
    """Straight, jerk-limited line to the target (ruckig)."""
    CIRCLE = "circle"
    """A horizontal circle of ``amplitude`` radius around the target, start = end (stirring)."""
    SAW = "saw"
    """Back and forth along world x by ``amplitude``, start = end (a cutting stroke)."""
    CHOP = "chop"
    """Down by ``amplitude`` and back up, start = end (a chopping stroke)."""
    DMP = "dmp"
    """A DMP with explicit kernel ``weights``, start = end."""


#: Shapes whose start and end coincide, so they can repeat (seed 002: N > 1 only then).
CLOSED_SHAPES = (Shape.CIRCLE, Shape.SAW, Shape.CHOP, Shape.DMP)


class Transit(str, Enum):
    """How a move gets from where the hand is to its target."""

    CLEAR = "clear"
    """Straight when nothing stands near the straight line; else up to a height that clears what stands in
    the way (and what the hand holds), across, and straight down onto the target."""
    DIRECT = "direct"
    """The straight line, whatever stands beside it."""


class Move(PrimitiveModel):
    """``move(p_des, P)``: the TCP to a position along a trajectory with parameters P = (W, T, N)."""

    kind: ClassVar[str] = "move"
    to: str | Position = Field(
        description="a position name (from `positions:` or `home`) or an inline position"
    )
    shape: Shape = Field(Shape.LINE, description="trajectory shape W")
    duration: float | None = Field(None, gt=0.0, le=120.0, description="T: duration of one repetition [s]")
    repetitions: int = Field(1, ge=1, le=50, description="N: how often the shape is repeated")
    amplitude: float | None = Field(
        None,
        gt=0.0,
        le=0.3,
        description="size of the shape [m] (circle radius, stroke length); "
        "a circle defaults to the container's inner radius minus a margin",
    )
    weights: tuple[tuple[float, ...], tuple[float, ...], tuple[float, ...]] | None = Field(
        None, description="shape dmp only: kernel weights, one row per world axis x, y, z"
    )
    speed: float | None = Field(None, gt=0.0, le=1.0, description="maximum TCP speed [m/s]")
    transit: Transit = Field(
        Transit.CLEAR,
        description="clear: over what stands in the way (up, across, down) when the straight line would "
        "sweep through it; direct: the straight line",
    )

    @model_validator(mode="before")
    @classmethod
    def _inline_position(cls, data: Any) -> Any:
        # `{move: {over: obj1, height: 0.1}}` is shorthand for `{move: {to: {over: obj1, height: 0.1}}}`.
        if isinstance(data, str):
            return {"to": data}
        if isinstance(data, dict) and "to" not in data and any(k in data for k in RELATIONS):
            return {"to": data}
        return data

    @classmethod
    def written_as(cls) -> Any:
        return str | cls | Position

    def anchors(self) -> tuple[str, ...]:
        if isinstance(self.to, Position) and self.to.anchor.value in ROLES:
            return (self.to.anchor.value,)
        return ()

    @property
    def label(self) -> str:
        target = self.to if isinstance(self.to, str) else self.to.describe()
        extra = "" if self.shape is Shape.LINE else f", {self.shape.value}"
        if self.repetitions > 1:
            extra += f" x{self.repetitions}"
        return f"move({target}{extra})"


#: The anchors that are roles (not the goal point).
ROLES = {role.value for role in Role}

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
#: The position relations that put what the hand carries down on something (their last leg is guarded).
PUTTING_DOWN = ("onto", "covering", "inside")


def pose_error(pos: np.ndarray, rot: np.ndarray, target: Target) -> tuple[float, float]:
    """Position [m] and rotation angle [rad] between a pose and a target."""
    return float(np.linalg.norm(pos - target.pos)), float(
        np.linalg.norm(cartesian.rotation_vector(rot.T @ target.rot))
    )


@register(Move)
class MovePrimitive(Behaviour):
    """A running ``move``.

    Attributes:
        spec: the spec primitive. target: the resolved final TCP pose (after :meth:`start`).
        reference: the current Cartesian reference (position [m], rotation), for traces and tests.
        carried: the object the hand carried as the move started (what it takes somewhere), or None.
        pushed: for a push that should bring an object to the goal, that object and the goal point [m].
    """

    def __init__(self, spec: Move, ctx: PrimitiveContext) -> None:
        super().__init__(ctx)
        self.spec = spec
        self.label = spec.label
        self.target: Target | None = None
        self.reference: tuple[np.ndarray, np.ndarray] | None = None
        self._reference: tracking.JointReference | None = None
        self._path: tracking.PathFollower | None = None
        self._settle = 0.0
        self._converged = False
        self._done = False
        self._guard_from: int | None = None  # the path sample from which a push up ends the move
        self._held = False  # the hand carried an object when the move started
        self._payload = 0.0  # its mass [kg] (the wrist carries its weight)
        self.carried: SceneObject | None = None
        self.pushed: tuple[SceneObject, np.ndarray] | None = None
        self._offset = np.zeros(3)  # the carried object's centre in the TCP frame at the start [m]

    def start(self) -> None:
        """Resolves the target, checks it (and a shaped path) with a full IK solve, and plans the reference.

        Raises:
            PrimitiveError: unknown position, unbound role, or an unreachable target (named, with residual).
        """
        ctx = self.ctx
        target = positions.resolve(self.spec.to, ctx, self.label)
        held = positions.held_object(ctx)
        self._held = held is not None
        self._payload = float(ctx.model.body_subtreemass[held.body]) if held is not None else 0.0
        self.carried = held if held is not None and held is not positions.held_tool(ctx) else None
        if self.carried is not None:
            tcp_pos, tcp_rot = ctx.robot.tcp_pose(ctx.data)
            self._offset = tcp_rot.T @ (self.carried.position(ctx.data) - tcp_pos)
        self.pushed = self._push_to_goal()
        self._reference = tracking.JointReference(ctx, self.label)
        self._check_reachable(target.pos, target.rot, target.what)
        start_pos, start_rot = self._reference.tcp_pose()
        if self.spec.shape is Shape.LINE:
            path = self._legs(start_pos, start_rot, target.pos, target.rot, target)
            self.target = target
        else:
            points = shapes.shape_path(self.spec, target, ctx)
            for k in np.linspace(0, len(points) - 1, SHAPE_CHECKS).astype(int):
                self._check_reachable(
                    points[k], target.rot, f"{target.what}, {self.spec.shape.value} point {k}"
                )
            lead_in = self._legs(start_pos, start_rot, points[0], target.rot, target)
            shape = tracking.CartesianPath(points, np.broadcast_to(target.rot, (len(points), 3, 3)))
            path = lead_in.then(shape)
            self.target = positions.Target(points[-1].copy(), target.rot, target.what, target.anchor)
        self._path = tracking.PathFollower(self._reference, path) if len(path) else None
        self.reference = (start_pos, start_rot)

    def _legs(
        self,
        start_pos: np.ndarray,
        start_rot: np.ndarray,
        goal: np.ndarray,
        goal_rot: np.ndarray,
        target: Target,
    ) -> tracking.CartesianPath:
        """The reference from the start to ``goal``: one straight line, or (``transit: clear``) the legs
        over what stands in the way; the hand turns on the leg across (or the only leg)."""
        points = [start_pos, goal]
        if self.spec.transit is Transit.CLEAR:
            position = self._position()
            inside = self._inside()
            toward = position.toward if position is not None else None
            pushed_to = (
                self.ctx.objects.get(Role(toward.value))
                if toward is not None and toward.value in ROLES
                else None
            )
            points = transit.waypoints(
                self.ctx, start_pos, goal, target.anchor, inside=inside, toward=pushed_to
            )
            try:
                for point in points[1:-1]:
                    self._check_reachable(point, goal_rot, f"{target.what}, passing over at {point[2]:.3f} m")
            except PrimitiveError:
                points = [start_pos, goal]  # the clearance height is out of reach: straight, as asked of old
        turn = max(range(len(points) - 1), key=lambda i: np.linalg.norm(points[i + 1][:2] - points[i][:2]))
        path: tracking.CartesianPath | None = None
        rot = start_rot
        for i in range(len(points) - 1):
            end_rot = goal_rot if i >= turn else rot
            leg = tracking.CartesianPath(
                *cartesian.CartesianLine(
                    points[i], rot, points[i + 1], end_rot, self.ctx.dt, self.spec.speed
                ).samples()
            )
            if i == len(points) - 2 and points[i + 1][2] < points[i][2] and self._puts_down():
                self._guard_from = len(path) if path is not None else 0
            path = leg if path is None else path.then(leg)
            rot = end_rot
        assert path is not None
        return path

    def _push_to_goal(self) -> tuple[SceneObject, np.ndarray] | None:
        """A push that should end with its object at the goal: that object and the goal point."""
        position = self._position()
        if position is None or position.relation != "behind" or not position.arrived:
            return None
        if position.toward is None or position.toward.value != "goal" or self.ctx.goal is None:
            return None
        obj = self.ctx.objects.get(Role(position.anchor.value))
        return (obj, np.asarray(self.ctx.goal, dtype=float)) if obj is not None else None

    def destination(self) -> np.ndarray | None:
        """Where the carried object's centre goes once the TCP is at the target [m]; None when the move
        carries nothing, or is shaped (it has no one place to go)."""
        if self.target is None or self.carried is None or self.spec.shape is not Shape.LINE:
            return None
        return self.target.pos + self.target.rot @ self._offset

    def _arrival_shortfall(self, guarded: bool) -> str:
        """Why the move, ending now, did not get where it was going, or ""."""
        assert self.target is not None
        if self.pushed is not None:
            obj, goal = self.pushed
            away = arrival.horizontal_distance(obj.position(self.ctx.data), goal)
            if away > arrival.placement_tolerance(obj):
                within = arrival.placement_tolerance(obj) * 100
                return (
                    f"left the {obj.name.replace('_', ' ')} {away * 100:.1f} cm from the goal "
                    f"(within {within:.1f} cm counts): the push did not bring it there"
                )
        destination = self.destination()
        if guarded and self.carried is not None and destination is not None:
            above = float(self.carried.position(self.ctx.data)[2] - destination[2])
            if above > arrival.ARRIVAL_TOLERANCE:
                push = float(self.ctx.robot.environment_force(self.ctx.data, self._payload)[2])
                return (
                    f"stopped with the {self.carried.name.replace('_', ' ')} {above * 100:.1f} cm above "
                    f"where it should rest ({self.target.what}): it met something on the way down (the "
                    f"wrist felt {push:.1f} N up)"
                )
            return ""
        if guarded:
            return ""
        away, _ = pose_error(*self.ctx.robot.tcp_pose(self.ctx.data), self.target)
        if away > arrival.ARRIVAL_TOLERANCE:
            return (
                f"stopped {away * 100:.1f} cm from its target {self.target.what}: the arm did not get there "
                f"in {SETTLE_TIMEOUT:g} s after its reference did"
            )
        return ""

    def _inside(self) -> bool:
        position = self._position()
        return position is not None and position.relation == "inside"

    def _puts_down(self) -> bool:
        """The move sets what the hand carries down (or reaches into a box): its last leg is guarded."""
        position = self._position()
        if position is None or position.relation not in PUTTING_DOWN:
            return False
        return position.relation == "inside" or self._held

    def _position(self) -> Position | None:
        """The move's position (None for ``home``)."""
        to = self.spec.to
        return self.ctx.positions.get(to) if isinstance(to, str) else to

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
        if self._blocked():
            self._reference.stop()
            self._done = True
            self.shortfall = self._arrival_shortfall(guarded=True)
            return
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
        if self._done:
            self.shortfall = self._arrival_shortfall(guarded=False)

    def _blocked(self) -> bool:
        """On a guarded leg: the environment pushes the hand up by more than ``thresholds.force``."""
        if self._guard_from is None or (self._path is not None and self._path.index < self._guard_from):
            return False
        push = float(self.ctx.robot.environment_force(self.ctx.data, self._payload)[2])
        return push > self.ctx.thresholds.force

    def stop(self) -> None:
        """Ends with the reference at rest where it is (an interrupted motion stops, it does not jump)."""
        if self._reference is not None:
            self._reference.stop()

    @property
    def done(self) -> bool:
        return self._done
