"""The MuJoCo world: the fsm layer's World protocol over a built scene (docs/design.md §2, §5).

One ``step`` is one control tick (20 ms): the running primitive sets the controller's references, then the
controller updates its gravity feed-forward and steps the physics for one control period. ``sense`` reads
the relations the sensors see now. A state's outputs run one after another; ``start`` replaces whatever ran.
A primitive that ends without doing its part (its ``shortfall``) ends the state's outputs there, and the
step's :class:`~secrun.fsm.world.Progress` says so. The world is ``Placing`` (:mod:`secrun.sim.placements`):
it judges whether each change happened where the running move was taking things, and what stays put.

Lifecycle::

    built = build_scene(scene, action, rng)     # secrun.sim.scene
    world = MujocoWorld(built, seed=0)          # settles the scene at home (a held tool gripped)
    outcome = execute(machine, world, ...)      # secrun.fsm
"""

from __future__ import annotations

from collections.abc import Sequence

import mujoco
import numpy as np

from secrun.exceptions import SceneError
from secrun.fsm.world import Misplacement, Progress, Relations, Shortfall
from secrun.sim.controller import Controller
from secrun.sim.placements import Placements
from secrun.sim.precondition import check_first_column
from secrun.sim.primitives import PrimitiveContext, SimPrimitive, build
from secrun.sim.scene import BuiltScene, mujoco_warnings, settle, unstable
from secrun.sim.sensing import Sensing
from secrun.spec import Primitive, RelationValue


class MujocoWorld:
    """A built scene, its controller, sensing and the primitives of the current state.

    Attributes:
        built: the scene. controller: the joint-impedance controller. sensing: sensors → relations.
        ctx: what the primitives see. start_time: sim time when the machine took over (after settling).
    """

    def __init__(
        self,
        built: BuiltScene,
        *,
        seed: int = 0,
        settle_time: float = 0.5,
        controller: Controller | None = None,
    ) -> None:
        """Settles the scene (it must come to rest at home) and prepares sensing and the primitives.

        Args:
            built: from :func:`secrun.sim.scene.build_scene`, with the action it serves.
            seed: seeds the primitives' random generator (noise, fault injection).
            settle_time: simulated time to let the scene come to rest before the machine starts [s].
            controller: the controller of a world that is already running (a task's next step): the scene
                is then neither settled nor checked against the first column; the run's precondition
                check says whether the step can start where the previous one left the world.

        Raises:
            SpecError: located in the scene file (a :class:`SceneError` for a scene built in code): the
                scene does not come to rest (``unstable-object``, ``mujoco-warning``) or a held tool is not
                gripped (``loose-grip``); located in the action file: its first column does not hold in the
                settled scene.
        """
        if built.action is None:
            raise SceneError("MujocoWorld needs a scene built for an action (build_scene(scene, action))")
        self.built = built
        self.model, self.data = built.model, built.data
        running = controller is not None
        self.controller: Controller = (
            controller if controller is not None else settle(built, duration=settle_time)
        )
        self._warnings = self.data.warning.number  # a live view of MuJoCo's warning counters
        self.start_time = float(self.data.time)
        self.sensing = Sensing(built)
        if not running:
            # A scene whose first column does not hold cannot serve the action: say so before the run,
            # located in the scene file, rather than as the run's precondition failure.
            check_first_column(built, self.sensing)
        self.ctx = PrimitiveContext.for_scene(
            built, self.controller, built.action, np.random.default_rng(seed)
        )
        self._queue: list[Primitive] = []
        self._index = 0
        self._running: SimPrimitive | None = None
        self.placements = Placements(
            self.data, built.objects, [f"S{i + 1}" for i in range(built.action.n_states)]
        )
        self._quat = np.zeros(4)
        #: The 0-based state whose outputs run now (None while holding still before the run).
        self.state: int | None = None
        self._names = {role.value: "the " + obj.name.replace("_", " ") for role, obj in built.objects.items()}

    # --- the World protocol -------------------------------------------------------------------------

    @property
    def time(self) -> float:
        """Simulated time since the machine took over [s]."""
        return float(self.data.time) - self.start_time

    @property
    def dt(self) -> float:
        return self.controller.control_period

    def sense(self) -> Relations:
        return self.sensing.sense(self.data)  # type: ignore[return-value]

    @property
    def names(self) -> dict[str, str]:
        """The scene objects as failure sentences name them: ``{"obj1": "the cup", ...}``."""
        return self._names

    def start(self, outputs: Sequence[Primitive], state: int | None = None) -> None:
        """Begins Y(state): stops the running primitive and queues ``outputs``; the first starts now, so an
        unreachable target is reported before any motion."""
        self.state = state
        self._stop_running()
        self.placements.begin(state)
        self._queue = list(outputs)
        self._index = 0
        self._start_next()

    def step(self) -> Progress:
        """One control tick: the running primitive sets references, then the physics advances.

        Raises:
            SpecError: MuJoCo warned (the simulation blew up and was reset), located at the object whose
                joint it names (``mujoco-warning``).
        """
        prim = self._running
        if prim is not None:
            prim.step()
        self.controller.tick()
        if self._warnings.any():
            # MuJoCo has reset the state of a blown-up simulation: nothing it shows from here is the world.
            raise unstable(self.built, mujoco_warnings(self.built), f"at {self.data.time:.2f} s of the run")
        if prim is not None and prim.done:
            self._stop_running(finished=True)
            if prim.shortfall:
                # What follows would build on what did not happen (lift a cup the hand could not let go).
                self._index = len(self._queue)
                return Progress(None, self._index, Shortfall(prim.label, prim.shortfall))
            self._index += 1
            self._start_next()
        return self.progress

    @property
    def done(self) -> bool:
        return self._running is None

    # --- the Placing protocol (secrun.sim.placements) -----------------------------------------------

    def judge_change(
        self, state: int, changes: Sequence[tuple[int, RelationValue, RelationValue]]
    ) -> Misplacement | None:
        return self.placements.judge_change(state, changes)

    def judge_end(self) -> Sequence[Misplacement]:
        return self.placements.judge_end()

    # --- beyond the protocol ------------------------------------------------------------------------

    @property
    def progress(self) -> Progress:
        prim = self._running
        return Progress(prim.label if prim is not None else None, self._index)

    def tool_pose(self) -> tuple[np.ndarray, np.ndarray]:
        """The working point now: position [m] and quaternion (w, x, y, z) — the TCP, or a held tool's tip."""
        # The very point the position relation follows, in the TCP's orientation (a held tool hangs in it).
        _, rot = self.built.robot.tcp_pose(self.data)
        mujoco.mju_mat2Quat(self._quat, rot.reshape(9))
        return self.sensing.working_point(self.data), self._quat.copy()

    def _start_next(self) -> None:
        self._running = None
        if self._index >= len(self._queue):
            return
        prim = build(self._queue[self._index], self.ctx)
        self._running = prim
        prim.start()
        self.placements.started(prim)

    def _stop_running(self, finished: bool = False) -> None:
        if self._running is not None:
            self._running.stop()
            self.placements.ended(self._running, finished)
            self._running = None
