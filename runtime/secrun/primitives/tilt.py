"""``tilt(θ, a)``: turn what the hand holds about a horizontal axis by a signed angle (pouring).

One file, as every primitive: the file model :class:`Tilt` and its behaviour :class:`TiltPrimitive`,
registered together. Written as

- ``{tilt: {angle: 100, toward: obj2}}``: tip the held object's top toward obj2's object (a cup poured into
  the bowl beside it) by 100°; a negative angle tips it back (or away);
- ``{tilt: {angle: -30, axis: x}}``: turn about the world's x (or y) axis, right-handed.

The axis runs through the **held object's centre** (with nothing held, the TCP): the cup turns where it
is, so a cup held over the bowl's rim stays there as it pours, rather than swinging out on the hand's
radius. With ``toward``, the axis is horizontal and at right angles to the line from that centre to the
target, so a positive angle takes the top straight toward it.

The motion is planned at start: one ruckig profile of the angle (jerk-limited, at most ``speed``; a held
object slips under a step in acceleration, as for move), turned into a TCP pose per control tick, the
joints from differential IK (mink) at waypoints (:mod:`secrun.sim.primitives.tracking`). Every tenth of
the turn is checked with a full IK solve first, so a tilt the wrist cannot make fails before motion. Like
move, it is done once the arm has arrived (or a second after its reference did); it says in its
``shortfall`` when the held object left the hand or did not turn with it.
"""

from __future__ import annotations

from enum import Enum
from typing import TYPE_CHECKING, ClassVar

import numpy as np
from pydantic import Field, model_validator

from secrun.exceptions import PrimitiveError
from secrun.spec.positions import Anchor
from secrun.spec.primitive import Behaviour, PrimitiveModel, lazy_import, register
from secrun.spec.vocabulary import Role

if TYPE_CHECKING:
    import ruckig

    from secrun.sim.objects import SceneObject
    from secrun.sim.primitives import cartesian, positions, tracking
    from secrun.sim.primitives.base import PrimitiveContext
else:
    ruckig = lazy_import("ruckig")
    cartesian = lazy_import("secrun.sim.primitives.cartesian")
    positions = lazy_import("secrun.sim.primitives.positions")
    tracking = lazy_import("secrun.sim.primitives.tracking")


class TiltAxis(str, Enum):
    """A horizontal world axis to tilt about."""

    X = "x"
    Y = "y"


#: The unit vector of each axis.
AXES = {TiltAxis.X: (1.0, 0.0, 0.0), TiltAxis.Y: (0.0, 1.0, 0.0)}


class Tilt(PrimitiveModel):
    """``tilt(θ, a)``: turn the held object about a horizontal axis through its centre by θ (pouring)."""

    kind: ClassVar[str] = "tilt"
    angle: float = Field(
        ge=-180.0,
        le=180.0,
        description="the signed angle [deg]: positive tips the held object's top toward `toward`, or turns "
        "right-handed about `axis`",
    )
    toward: Anchor | None = Field(
        None,
        description="tip toward this role's object (or the goal): the axis is horizontal, across the line "
        "from the held object to it",
    )
    axis: TiltAxis | None = Field(None, description="or: turn about this world axis (x or y)")
    speed: float = Field(45.0, gt=0.0, le=180.0, description="the largest angular speed [deg/s]")

    @model_validator(mode="after")
    def _one_axis(self) -> Tilt:
        if self.angle == 0.0:
            raise ValueError("a tilt by 0 degrees turns nothing: give a signed angle, e.g. angle: 90")
        if (self.toward is None) == (self.axis is None):
            given = "both" if self.toward is not None else "neither"
            raise ValueError(
                "a tilt needs exactly one of 'toward' (an object to tip toward) or 'axis' (x or y); "
                f"got {given}"
            )
        if self.toward is Anchor.TOOL:
            raise ValueError("a tilt tips toward an object or the goal, not toward the tool that tilts")
        return self

    def anchors(self) -> tuple[str, ...]:
        return (self.toward.value,) if self.toward is not None and self.toward is not Anchor.GOAL else ()

    @property
    def label(self) -> str:
        if self.axis is not None:
            return f"tilt({self.angle:g} deg about {self.axis.value})"
        assert self.toward is not None  # exactly one of the two (_one_axis)
        return f"tilt({self.angle:g} deg toward {self.toward.value})"


#: The tilt is done when the measured TCP is this close to its final pose: position [m], angle [rad].
POSITION_TOLERANCE = 0.003
ANGLE_TOLERANCE = np.radians(3.0)
#: The joint reference counts as converged on the final pose when its TCP is this close [m].
REFERENCE_TOLERANCE = 2e-4
#: Once the reference has arrived, the longest wait for the arm to get within tolerance [s].
SETTLE_TIMEOUT = 1.0
#: How many poses along the turn are checked with a full IK solve before motion.
REACH_CHECKS = 10
#: The held object fell short of the turn when it turned this much more or less than the hand [rad].
TURN_TOLERANCE = np.radians(10.0)
#: ``toward`` needs the target this far from the pivot, horizontally [m], to have a direction.
MIN_REACH = 0.01


def angle_profile(angle: float, max_speed: float, dt: float) -> np.ndarray:
    """The angle [rad] at each control tick after the start, from rest at 0 to rest at ``angle``, jerk-limited
    (ruckig: at most ``max_speed`` [rad/s], the TCP's angular acceleration and jerk limits of a move)."""
    _, accel, jerk = cartesian.ANGULAR_LIMITS
    otg = ruckig.Ruckig(1, dt)
    inp = ruckig.InputParameter(1)
    inp.current_position, inp.current_velocity, inp.current_acceleration = [0.0], [0.0], [0.0]
    inp.target_position, inp.target_velocity, inp.target_acceleration = [angle], [0.0], [0.0]
    inp.max_velocity, inp.max_acceleration, inp.max_jerk = [max_speed], [accel], [jerk]
    trajectory = ruckig.Trajectory(1)
    result = otg.calculate(inp, trajectory)
    if result not in (ruckig.Result.Working, ruckig.Result.Finished):
        raise RuntimeError(f"ruckig failed: {result}")  # only on invalid limits, never on user input
    times = dt * np.arange(1, int(trajectory.duration // dt) + 2)
    profile = np.array([trajectory.at_time(float(t))[0][0] for t in times])
    profile[-1] = angle  # the sample past the duration is the goal itself
    return profile


@register(Tilt)
class TiltPrimitive(Behaviour):
    """A running ``tilt``.

    Attributes:
        spec: the spec primitive. axis: the world unit axis it turns about (after :meth:`start`).
        pivot: the point it turns about [m]: the held object's centre, or the TCP.
        held: the object the hand held as the tilt started, or None.
        target: the final TCP pose (position [m], rotation). reference: the current Cartesian reference.
    """

    def __init__(self, spec: Tilt, ctx: PrimitiveContext) -> None:
        super().__init__(ctx)
        self.spec = spec
        self.label = spec.label
        self.axis = np.zeros(3)
        self.pivot = np.zeros(3)
        self.held: SceneObject | None = None
        self.target: tuple[np.ndarray, np.ndarray] | None = None
        self.reference: tuple[np.ndarray, np.ndarray] | None = None
        self._reference: tracking.JointReference | None = None
        self._path: tracking.PathFollower | None = None
        self._held_rot = np.eye(3)  # the held object's rotation at the start
        self._converged = False
        self._settle = 0.0
        self._done = False

    def start(self) -> None:
        """Fixes the pivot and the axis, plans the turn and checks it with full IK solves.

        Raises:
            PrimitiveError: ``toward`` a role the scene does not bind (or the held object itself, or one
                straight below it), or a pose along the turn the arm cannot reach.
        """
        ctx = self.ctx
        self._reference = tracking.JointReference(ctx, self.label)
        start_pos, start_rot = self._reference.tcp_pose()
        self.held = positions.held_object(ctx)
        if self.held is not None:
            self.pivot = self.held.position(ctx.data).copy()
            self._held_rot = self.held.rotation(ctx.data).copy()
        else:
            self.pivot = start_pos.copy()
        self.axis = self._axis()
        angles = angle_profile(np.radians(self.spec.angle), np.radians(self.spec.speed), ctx.dt)
        turns = np.array([cartesian.rotation_matrix(self.axis * a) for a in angles])
        points = self.pivot + (turns @ (start_pos - self.pivot)[:, None])[..., 0]
        rotations = turns @ start_rot
        self._check_reachable(points, rotations, angles)
        self.target = (points[-1].copy(), rotations[-1].copy())
        self._path = tracking.PathFollower(self._reference, tracking.CartesianPath(points, rotations))
        self.reference = (start_pos, start_rot)

    def _axis(self) -> np.ndarray:
        """The world unit axis of the turn."""
        if self.spec.axis is not None:
            return np.array(AXES[self.spec.axis])
        toward = self.spec.toward
        assert toward is not None
        if toward is Anchor.GOAL:
            if self.ctx.goal is None:
                raise PrimitiveError(self.label, "toward goal: the scene defines no goal point")
            point = np.asarray(self.ctx.goal, dtype=float)
            what = "the goal"
        else:
            obj = self.ctx.objects.get(Role(toward.value))
            if obj is None:
                raise PrimitiveError(self.label, f"toward {toward.value}: the scene binds no object to it")
            if obj is self.held:
                raise PrimitiveError(self.label, f"toward {toward.value}: that is the object the hand holds")
            point, what = obj.position(self.ctx.data), f"the {obj.name.replace('_', ' ')}"
        direction = np.append(point[:2] - self.pivot[:2], 0.0)
        distance = float(np.linalg.norm(direction))
        if distance < MIN_REACH:
            raise PrimitiveError(
                self.label, f"toward {toward.value}: {what} stands straight below, no side to tip toward"
            )
        # Turning +θ about z × d takes z toward d: the top tips toward the target.
        return np.cross((0.0, 0.0, 1.0), direction / distance)

    def _check_reachable(self, points: np.ndarray, rotations: np.ndarray, angles: np.ndarray) -> None:
        assert self._reference is not None
        q = self._reference.q
        for k in np.linspace(0, len(points) - 1, REACH_CHECKS + 1).astype(int)[1:]:
            try:
                q = self.ctx.ik.solve(points[k], rotations[k], q_init=q, label=self.label)
            except PrimitiveError as err:
                reason = str(err).removeprefix(f"{err.primitive}: ")
                raise PrimitiveError(
                    self.label,
                    f"tilted by {np.degrees(angles[k]):.0f} deg the hand is out of reach: {reason}",
                    target=err.target,
                ) from err

    def step(self) -> None:
        """Advances the turn by one control tick, then lets the arm arrive at its final pose."""
        assert self.target is not None and self._reference is not None and self._path is not None, "start()"
        if not self._path.finished:
            self.reference = self._path.step()
            return
        pos, rot = self.target
        if not self._converged:
            self._reference.track(pos, rot)
            self._converged = float(np.linalg.norm(self._reference.tcp_pose()[0] - pos)) < REFERENCE_TOLERANCE
            if self._converged:
                self._reference.hold()
        self.reference = (pos, rot)
        self._settle += self.ctx.dt
        tcp_pos, tcp_rot = self.ctx.robot.tcp_pose(self.ctx.data)
        arrived = (
            float(np.linalg.norm(tcp_pos - pos)) < POSITION_TOLERANCE
            and float(np.linalg.norm(cartesian.rotation_vector(tcp_rot.T @ rot))) < ANGLE_TOLERANCE
        )
        self._done = arrived or self._settle >= SETTLE_TIMEOUT
        if self._done:
            self.shortfall = self._turn_shortfall()

    def turned(self) -> float:
        """How far the held object has turned since the start [deg] (0 with nothing held)."""
        if self.held is None:
            return 0.0
        relative = self.held.rotation(self.ctx.data) @ self._held_rot.T
        return float(np.degrees(np.linalg.norm(cartesian.rotation_vector(relative))))

    def _turn_shortfall(self) -> str:
        """Why the tilt, ending now, did not turn what it held, or ""."""
        if self.held is None:
            return ""
        name = self.held.name.replace("_", " ")
        if positions.held_object(self.ctx) is not self.held:
            return f"the {name} left the hand while it turned"
        if abs(self.turned() - abs(self.spec.angle)) > np.degrees(TURN_TOLERANCE):
            return (
                f"the {name} turned {self.turned():.0f} deg of the hand's {abs(self.spec.angle):g}: it "
                "slipped in the pads"
            )
        return ""

    def stop(self) -> None:
        """Ends with the reference at rest where it is (an interrupted turn stops, it does not jump)."""
        if self._reference is not None:
            self._reference.stop()

    @property
    def done(self) -> bool:
        return self._done
