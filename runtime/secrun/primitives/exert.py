"""``exert(f, P)``: parallel force/position control with a guarded approach (seed 002 §II-B.3).

One file, as every primitive: the file model :class:`Exert` (``{exert: {force: 10, direction: down}}``)
and its behaviour :class:`ExertPrimitive`, registered together.

Phases:

1. *Guarded approach*: the Cartesian reference moves along the force direction at ``approach_speed`` until
   the wrist force along it exceeds the action's force threshold (or, with an empty hand, a pad touches).
2. *Press*: latched at that contact, an integrator on the reference's position along the direction drives
   the measured force to the commanded one (an admittance on the joint-impedance arm); the free directions
   stay position-controlled and may follow a motion (e.g. a saw stroke). It lasts ``duration``.

Retracting is left to the next move. Why an integrator on the reference rather than a force term in the
torque: the 1 kHz feedback then stays in C inside ``mj_step`` (see controller.py), and the integrator,
latched on contact and clamped, cannot wind up before contact (an integrator latched on the raw wrist
force winds up before contact and slams the surface when it comes).

The contact force is estimated from the wrist F/T sensor (:meth:`Robot.environment_force`: the reading less
the weight of the gripper and of whatever it holds).
"""

from __future__ import annotations

from enum import Enum
from typing import TYPE_CHECKING, ClassVar

import numpy as np
from pydantic import Field

from secrun.exceptions import PrimitiveError
from secrun.primitives.move import Shape
from secrun.spec.base import Model
from secrun.spec.primitive import Behaviour, PrimitiveModel, lazy_import, register

if TYPE_CHECKING:
    from secrun.sim.primitives import positions, shapes, tracking
    from secrun.sim.primitives.base import PrimitiveContext
else:
    positions = lazy_import("secrun.sim.primitives.positions")
    shapes = lazy_import("secrun.sim.primitives.shapes")
    tracking = lazy_import("secrun.sim.primitives.tracking")


class Direction(str, Enum):
    """A direction in world axes (or toward the scene's goal)."""

    DOWN = "down"
    UP = "up"
    PLUS_X = "+x"
    MINUS_X = "-x"
    PLUS_Y = "+y"
    MINUS_Y = "-y"
    TOWARD_GOAL = "toward_goal"


class Motion(Model):
    """The motion an ``exert`` performs in the directions free of force control."""

    shape: Shape = Shape.LINE
    amplitude: float = Field(0.0, ge=0.0, le=0.3, description="size of the shape [m]")
    repetitions: int = Field(1, ge=1, le=50)
    weights: tuple[tuple[float, ...], tuple[float, ...], tuple[float, ...]] | None = None


class Exert(PrimitiveModel):
    """``exert(f_des, P)``: parallel force/position control with a guarded approach."""

    kind: ClassVar[str] = "exert"
    force: float = Field(gt=0.0, le=60.0, description="desired contact force [N]")
    direction: Direction = Field(Direction.DOWN, description="the force-controlled direction")
    duration: float = Field(1.0, gt=0.0, le=60.0, description="time spent exerting once in contact [s]")
    motion: Motion | None = Field(None, description="motion in the free directions while exerting")
    approach_speed: float = Field(0.02, gt=0.0, le=0.1, description="guarded approach speed [m/s]")

    @property
    def label(self) -> str:
        motion = f", {self.motion.shape.value}" if self.motion and self.motion.shape is not Shape.LINE else ""
        return f"exert({self.force:g} N {self.direction.value}{motion})"


#: Unit vectors of the world directions.
DIRECTIONS = {
    Direction.DOWN: (0.0, 0.0, -1.0),
    Direction.UP: (0.0, 0.0, 1.0),
    Direction.PLUS_X: (1.0, 0.0, 0.0),
    Direction.MINUS_X: (-1.0, 0.0, 0.0),
    Direction.PLUS_Y: (0.0, 1.0, 0.0),
    Direction.MINUS_Y: (0.0, -1.0, 0.0),
}
#: The guarded approach gives up after this travel without contact [m]: the exert then ends with its
#: shortfall, which the postcondition failure names as the cause, as for a grasp on nothing.
MAX_APPROACH = 0.3
#: Time constant of the force loop [s]: the integrator gain is 1 / (stiffness · this).
FORCE_TIME_CONSTANT = 0.15
#: The reference may go at most this far past the contact point into the surface [m]. It never goes back
#: above it: pulling back on a contact a few ticks old (an impact's spike over the target) lifts the hand off.
MAX_PRESS_DEPTH = 0.04
#: Low-pass time constant of the measured wrist force [s] (the weight of each tick's sample follows from
#: the control tick: 0.3 at 10 ms, 0.51 at 20 ms), so the filter smooths alike at any tick rate.
FORCE_FILTER_TIME = 0.028


@register(Exert)
class ExertPrimitive(Behaviour):
    """A running ``exert``.

    Attributes:
        spec: the spec primitive. direction: the force direction, world unit vector.
        force: the filtered contact force along the direction [N] (what the tool applies).
        contact_point: the reference position latched at contact [m], None before.
        pressing_time: time since contact [s].
        reference: the current Cartesian reference (position [m], rotation).
    """

    def __init__(self, spec: Exert, ctx: PrimitiveContext) -> None:
        super().__init__(ctx)
        self.spec = spec
        self.label = spec.label
        self.direction = np.zeros(3)
        self.force = 0.0
        self.contact_point: np.ndarray | None = None
        self.pressing_time = 0.0
        self.reference: tuple[np.ndarray, np.ndarray] | None = None
        self._reference: tracking.JointReference | None = None
        self._depth = 0.0
        self._gain = 0.0
        self._travel = 0.0
        self._motion = np.zeros((1, 3))
        self._tick = 0
        self._payload = 0.0  # the held object's mass [kg]
        self._alpha = 1.0
        self._empty_hand = True

    def start(self) -> None:
        """Fixes the direction, the carried mass and the free-direction motion.

        Raises:
            PrimitiveError: ``toward_goal`` in a scene with no goal.
        """
        ctx = self.ctx
        self._reference = tracking.JointReference(ctx, self.label)
        pos, rot = self._reference.tcp_pose()
        self.reference = (pos, rot)
        if self.spec.direction is Direction.TOWARD_GOAL:
            if ctx.goal is None:
                raise PrimitiveError(self.label, "direction toward_goal: the scene defines no goal point")
            push = np.asarray(ctx.goal, dtype=float)[:2] - pos[:2]
            self.direction = np.append(push / max(float(np.linalg.norm(push)), 1e-9), 0.0)
        else:
            self.direction = np.array(DIRECTIONS[self.spec.direction])
        held = positions.held_object(ctx)
        self._empty_hand = held is None
        self._payload = float(ctx.model.body_subtreemass[held.body]) if held is not None else 0.0
        if self.spec.motion is not None:
            offsets = shapes.motion_offsets(self.spec.motion, self.spec.duration, ctx.dt)
            # Only the free directions move: the force direction is the integrator's.
            self._motion = offsets - np.outer(offsets @ self.direction, self.direction)
        self._alpha = 1.0 - float(np.exp(-ctx.dt / FORCE_FILTER_TIME))
        self._measure(alpha=1.0)

    def _measure(self, alpha: float | None = None) -> None:
        """Updates :attr:`force` from the wrist sensor, low-passed (``alpha``: the new sample's weight)."""
        alpha = self._alpha if alpha is None else alpha
        f_env = self.ctx.robot.environment_force(self.ctx.data, self._payload)
        # The surface pushes back against the direction: the tool applies -f_env along it.
        self.force += alpha * (float(-f_env @ self.direction) - self.force)

    def _stiffness(self) -> float:
        """The arm's Cartesian stiffness along the direction at the reference [N/m] (joint stiffness)."""
        assert self._reference is not None
        jac = self.ctx.robot.kinematics.tcp_jacobian(self._reference.q)[:3]
        compliance = jac @ np.diag(1.0 / self.ctx.robot.stiffness) @ jac.T
        return 1.0 / float(self.direction @ compliance @ self.direction)

    def step(self) -> None:
        """One control tick of the approach or the press."""
        ctx = self.ctx
        self._measure()
        pos, rot = self.reference  # type: ignore[misc]
        if self.contact_point is None:
            limit = ctx.thresholds.touch_force
            touched = self._empty_hand and max(ctx.robot.touch(ctx.data)) > limit
            if self.force > ctx.thresholds.force or touched:
                self.contact_point = pos.copy()
                self._gain = 1.0 / (self._stiffness() * FORCE_TIME_CONSTANT)
            else:
                if self._travel >= MAX_APPROACH:
                    self.shortfall = (
                        f"no contact within {MAX_APPROACH:.2f} m {self.spec.direction.value} "
                        f"(wrist force {self.force:.1f} N, threshold {ctx.thresholds.force:g} N)"
                    )
                    return
                step = self.spec.approach_speed * ctx.dt
                self._travel += step
                self._follow(pos + step * self.direction, rot)
                return
        self.pressing_time += ctx.dt
        error = self.spec.force - self.force
        self._depth = float(np.clip(self._depth + self._gain * error * ctx.dt, 0.0, MAX_PRESS_DEPTH))
        motion = self._motion[min(self._tick, len(self._motion) - 1)]
        self._tick += 1
        self._follow(self.contact_point + self._depth * self.direction + motion, rot)

    def _follow(self, pos: np.ndarray, rot: np.ndarray) -> None:
        assert self._reference is not None
        self._reference.track(pos, rot)
        self.reference = (pos, rot)

    def stop(self) -> None:
        """Ends with the reference at rest where it is (an interrupted motion stops, it does not jump)."""
        if self._reference is not None:
            self._reference.stop()

    @property
    def done(self) -> bool:
        return bool(self.shortfall) or (
            self.contact_point is not None and self.pressing_time >= self.spec.duration
        )
