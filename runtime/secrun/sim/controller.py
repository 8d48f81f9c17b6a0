"""Joint-impedance torque control of the LWR IV: τ = K(q_ref − q) − D q̇ + g(q), g from Pinocchio.

Design (why it is split this way): the runtime must cost at most 1.3× bare ``mj_step``, and a Python torque
law at every 1 ms step costs about 0.25× on its own (measured on a prototype of this loop). So the
feedback part runs in C inside ``mj_step``: each arm actuator is a MuJoCo ``general`` actuator with force
``K·ctrl − K·q − D·q̇`` (gainprm K, biasprm (0, −K, −D)); under ``implicitfast`` its damping is integrated
implicitly, which keeps the light wrist stable at 1 ms. The gravity torque enters through the same input:
writing ``ctrl = q_ref + g(q)/K`` gives exactly ``τ = K(q_ref − q) − D q̇ + g(q)``, and the actuator's
``forcerange`` (the torque limits) then clips the whole torque, gravity included, as the real drive would.
g(q) is recomputed once per control tick; the impedance itself acts at every 1 ms physics step, in C.

Why a 20 ms tick (50 Hz): the tick is where Python runs — the primitives update the references, sensing
reads the relations, the machine steps — so its rate sets what the runtime costs beside bare physics.
bench/control_loop.py measured put_on at 2.06× bare with a 10 ms tick and 1.54× with 20 ms; every action
succeeds at both. 50 Hz is also the rate of the seed's vision relations, and with the velocity feed-forward
of the primitives (sim/primitives/tracking.py) the arm follows a moving reference within millimetres.

Lifecycle::

    ctl = Controller(robot, data)        # q_ref = current q, gripper reference = current opening
    ctl.set_reference(q_ref)             # any time: the next update() uses it
    ctl.set_gripper(opening)             # commanded opening between the pads [m]
    ctl.tick()                           # update() (g(q) → ctrl) then step() (one control period)
"""

from __future__ import annotations

import mujoco
import numpy as np

from secrun.exceptions import PrimitiveError
from secrun.sim.robot import Robot

#: The default control tick [s] (see the module docstring for why 20 ms).
CONTROL_PERIOD = 0.02


class Controller:
    """Joint impedance with Pinocchio gravity feed-forward for one robot in one MuJoCo simulation.

    Attributes:
        robot: the robot it drives. data: the simulation state it writes ``ctrl`` of.
        steps_per_tick: physics steps per control tick (``round(control_period / timestep)``).
        q_ref: the joint reference [rad] (a copy is kept; change it with :meth:`set_reference`).
    """

    def __init__(self, robot: Robot, data: mujoco.MjData, control_period: float = CONTROL_PERIOD) -> None:
        """Starts holding the current configuration.

        Args:
            robot: the robot bound to ``data``'s model.
            data: the simulation state.
            control_period: time between gravity updates [s]; a multiple of the model's timestep.
        """
        self.robot = robot
        self.data = data
        self.model = robot.model
        self.steps_per_tick = max(1, round(control_period / self.model.opt.timestep))
        self.q_ref = robot.q(data).copy()
        self._inv_k = 1.0 / robot.stiffness
        self.set_gripper(robot.opening(data))
        self.update()

    @property
    def control_period(self) -> float:
        """Time advanced by one :meth:`tick` [s]."""
        return self.steps_per_tick * self.model.opt.timestep

    def set_reference(self, q_ref: np.ndarray, label: str = "move") -> None:
        """Sets the joint reference [rad] used from the next :meth:`update` on.

        Args:
            q_ref: the 7 arm angles.
            label: the primitive asking, for the error message.

        Raises:
            PrimitiveError: a reference angle lies outside its joint's limits.
        """
        q_ref = np.asarray(q_ref, dtype=float)
        bad = self.robot.limits.violations(q_ref)
        if bad:
            raise PrimitiveError(label, "joint reference outside the joint limits: " + "; ".join(bad))
        self.q_ref[:] = q_ref

    def set_gripper(self, opening: float) -> None:
        """Commands the pad opening [m], clipped to [0, 0.10]; 0 closes with the full grip force."""
        self.data.ctrl[self.robot.gripper_ctrl] = min(max(opening, 0.0), self.robot.max_opening)

    def update(self) -> None:
        """Writes ``ctrl = q_ref + g(q)/K`` for the arm from the current state (one control tick's work)."""
        g = self.robot.kinematics.gravity(self.robot.full_q(self.data))
        self.data.ctrl[self.robot.ctrl_ids] = self.q_ref + g * self._inv_k

    def step(self, n: int | None = None) -> None:
        """Advances the physics by ``n`` steps (default one control period) without touching ``ctrl``."""
        mujoco.mj_step(self.model, self.data, nstep=self.steps_per_tick if n is None else n)

    def tick(self) -> None:
        """One control tick: :meth:`update`, then :meth:`step` for one control period."""
        self.update()
        self.step()

    def run(self, duration: float) -> None:
        """Holds or tracks the current references for ``duration`` seconds of simulated time."""
        for _ in range(max(1, round(duration / self.control_period))):
            self.tick()

    def torque(self) -> np.ndarray:
        """The arm torques the actuators apply now [Nm] (after the torque limits)."""
        return self.data.actuator_force[self.robot.ctrl_ids].copy()
