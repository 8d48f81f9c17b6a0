"""The whole task world at one moment, for a task's trace: every object's pose, and which of *every* pair of
the task's objects touch and which objects the camera cannot see — the ground truth of the task's chain.

The pairs the current step binds to roles are judged by that step's own sensing, exactly as a single
action's trace judges them (:meth:`secrun.sim.sensing.Sensing.vision_touching`, :attr:`Sensing.hidden`), so
a task's trace and its steps agree where both speak. Every other pair is judged the same way from the task
world's contact sensors (one per pair of objects, :mod:`secrun.sim.task_scene`): in contact but not through
a third object, or closer than the step's ``contact_margin`` with no third object across the gap
(:mod:`secrun.sim.nearness`, any other task object counting as third); content touches its container and
the hand while the TCP is inside it. An object no step binds now is absent as for a step's own
(:class:`secrun.sim.visibility.Visibility`: covered, or out of the camera's view; what the hand carries
hides it only by enclosing it), checked every :data:`RAY_PERIOD` reads and at once when a pair changes;
the hand and the table are never absent.
"""

from __future__ import annotations

from itertools import combinations

import mujoco
import numpy as np

from secrun.sim.nearness import Between
from secrun.sim.objects import SceneObject
from secrun.sim.scene_state import SceneState, scene_state
from secrun.sim.sensing import PAIR_INDEX, ROLES
from secrun.sim.task_scene import PADS, TaskWorld
from secrun.sim.visibility import Visibility
from secrun.sim.world import MujocoWorld
from secrun.spec import Role

#: Reads between two ray checks of the objects no step binds (the step's sensing checks its own).
RAY_PERIOD = 5


class TaskSceneReader:
    """Reads :class:`~secrun.sim.scene_state.SceneState` of a task world over all its objects, step by step.

    Attributes:
        names: every task object, the hand and the table first (the trace header's ``objects``).
        pairs: every pair of objects, as index pairs into ``names`` (``combinations`` order).
    """

    def __init__(self, world: TaskWorld) -> None:
        self.world = world
        self.names: tuple[str, ...] = tuple(world.objects)
        self.pairs: tuple[tuple[int, int], ...] = tuple(combinations(range(len(self.names)), 2))
        self._pair_of = {pair: k for k, pair in enumerate(self.pairs)}  # looked up in every read
        self._hand = self.names.index("hand")
        index = {name: i for i, name in enumerate(self.names)}
        objects = [world.objects[n] for n in self.names]
        self._objects = objects
        self._bodies = np.array([o.body for o in objects], dtype=np.int64)
        self._content = [i for i, o in enumerate(objects) if o.kind == "content"]
        containers = {n: world.task.scene.objects[n].inside for n in world.task.scene.objects}
        self._container = {i: index[containers[self.names[i]]] for i in self._content}
        # Per pair, the contact sensor's address (-1: content, which has none).
        self._adr = np.array(
            [world.contact_sensors.get((self.names[a], self.names[b]), -1) for a, b in self.pairs],
            dtype=np.int64,
        )
        pads = [
            np.array([world.contact_sensors.get((pad, n), -1) for n in self.names], dtype=np.int64)
            for pad in PADS
        ]
        self._pads = np.stack(pads)
        self._members = {i: np.array(o.geoms, dtype=np.int64) for i, o in enumerate(objects) if o.geoms}
        self._between: Between | None = None
        self._step: MujocoWorld | None = None
        self._role_pairs = np.zeros(0, dtype=np.int64)
        self._role_rows = np.zeros(0, dtype=np.int64)
        self._role_objects: dict[int, int] = {}
        self._visibility: list[tuple[Visibility, list[int]]] = []
        self._absent = np.zeros(len(self.names), dtype=bool)
        self._last: np.ndarray | None = None
        self._reads = 0

    def begin(self, step: MujocoWorld) -> None:
        """The step whose sensing judges its role pairs from now on; the others are judged here."""
        self._step = step
        # Gaps and contacts between every two objects, with any other object between them.
        self._between = Between(self.world.model, self._members, step.sensing.thresholds.contact_margin)
        index = {name: i for i, name in enumerate(self.names)}
        role_object = {r: index[obj.name] for r, obj in step.built.objects.items()}
        self._role_objects = {index[obj.name]: ROLES.index(r) for r, obj in step.built.objects.items()}
        rows = {}
        for row, (a, b) in enumerate(PAIR_INDEX):
            ra, rb = ROLES[int(a)], ROLES[int(b)]
            if ra in role_object and rb in role_object:
                rows[tuple(sorted((role_object[ra], role_object[rb])))] = row
        self._role_pairs = np.array([k for k, p in enumerate(self.pairs) if p in rows], dtype=np.int64)
        self._role_rows = np.array([rows[p] for p in self.pairs if p in rows], dtype=np.int64)
        # The others the camera may miss, two per ray check, with what the hand carries in the tool slot so
        # that it blocks a ray only where it encloses the object looked at.
        # A held tool takes the slot: the robot's own, it hides nothing (a knife over the carrot).
        carried = step.built.held_tool() or step.built.objects.get(Role.OBJ1)
        free = [
            i
            for i, o in enumerate(self._objects)
            if i not in self._role_objects and o.kind not in ("hand", "table", "content")
        ]
        self._visibility = []
        filled = {c: i for i, c in self._container.items()}  # container -> its content
        alone = [i for i in free if i in filled]
        paired = [i for i in free if i not in filled]
        # A container shares its ray check with its content (a ray meeting the liquid has reached inside).
        groups = [([i], [self._objects[filled[i]]]) for i in alone]
        groups += [(paired[k : k + 2], []) for k in range(0, len(paired), 2)]
        for group, content in groups:
            slots: list[SceneObject | None] = [carried, *(self._objects[i] for i in group), *content]
            slots += [None] * (4 - len(slots))
            self._visibility.append((Visibility(self.world.model, self.world.camera, slots, 1), group))
        self._reads = 0

    def relations(self) -> np.ndarray:
        """Touching per pair (``pairs`` order), then hidden per object: what a change is judged on."""
        step = self._step
        assert step is not None, "begin(step) first"
        data = self.world.data
        touching = np.zeros(len(self.pairs), dtype=bool)
        sensed = self._adr >= 0
        touching[sensed] = data.sensordata[self._adr[sensed]] > 0
        between = self._between
        assert between is not None
        lo, hi = between.boxes(data, self._reads)
        low, high = self._object_boxes(lo, hi)
        for k, (a, b) in enumerate(self.pairs):
            if self._adr[k] < 0:
                continue
            if touching[k]:
                touching[k] = not between.through(data, a, b, self._reads)
            elif (np.maximum(low[b] - high[a], low[a] - high[b]) < between.margin).all():
                touching[k] = between.near(data, a, b, self._reads)
        for i in self._content:
            touching[self._pair(i, self._container[i])] = True
            touching[self._pair(i, self._hand)] = self._objects[i].contains(
                data, data.site_xpos[step.built.robot.tcp_site]
            )
        if self._role_pairs.size:
            touching[self._role_pairs] = step.sensing.vision_touching(data)[self._role_rows]
        changed = self._last is None or not np.array_equal(touching, self._last)
        if changed or self._reads % RAY_PERIOD == 0:
            self._cast(data)
        self._reads += 1
        self._last = touching
        absent = self._absent.copy()
        hidden = step.sensing.hidden
        for i, role in self._role_objects.items():
            absent[i] = bool(hidden[role])
        for i in self._content:
            absent[i] = absent[self._container[i]]
        return np.concatenate((touching, absent))

    def read(self, relations: np.ndarray | None = None) -> SceneState:
        """The world now; ``relations`` (from :meth:`relations`, this tick) spares reading them again."""
        step = self._step
        assert step is not None, "begin(step) first"
        data = self.world.data
        relations = self.relations() if relations is None else relations
        pos, quat = step.tool_pose()
        wrench = self.world.robot.environment_wrench(data)
        tool = np.concatenate((pos, quat))
        return scene_state(self.names, self.pairs, self._bodies, relations, data, tool, wrench)

    def _pair(self, a: int, b: int) -> int:
        return self._pair_of[(min(a, b), max(a, b))]

    def _cast(self, data: mujoco.MjData) -> None:
        carried = 0 if self._carried(data) else None
        for visibility, group in self._visibility:
            hidden = visibility.recast(data, carried)
            for slot, i in enumerate(group, start=1):
                self._absent[i] = bool(hidden[slot])

    def _carried(self, data: mujoco.MjData) -> bool:
        """Both pads touch the step's obj1: the hand carries it."""
        step = self._step
        assert step is not None
        obj = step.built.objects.get(Role.OBJ1)
        if obj is None:
            return False
        i = self.names.index(obj.name)
        adr = self._pads[:, i]
        return bool((adr >= 0).all() and (data.sensordata[adr] > 0).all())

    def _object_boxes(self, lo: np.ndarray, hi: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Per object, the world box around its geoms' boxes ``lo``, ``hi`` (empty for content)."""
        assert self._between is not None
        low = np.full((len(self.names), 3), np.inf)
        high = np.full((len(self.names), 3), -np.inf)
        for i in self._members:
            rows = self._between.rows(i)
            low[i], high[i] = lo[rows].min(0), hi[rows].max(0)
        return low, high


__all__ = ("RAY_PERIOD", "TaskSceneReader")
