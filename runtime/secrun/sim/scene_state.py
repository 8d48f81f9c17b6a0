"""The whole world at one moment, for traces (docs/trace.md): every object's pose, the tool's working point,
the wrist wrench, which of *every* pair of objects touch and which objects the camera cannot see.

One reader, :class:`SceneReader`, for both kinds of work: a single action is a world whose objects are its
scene's, with one step; a task's world (:mod:`secrun.sim.task_scene`) has every task object and a step per
action. The objects are, for a single action, the scene's bound objects in role order (tool, obj1, obj2,
place), then the robot's hand, named :data:`HAND`, when the tool is a held tool (the hand is then no role,
but it is in the scene); for a task, every task object, the hand and the table first.

The pairs the current step binds to roles are judged by that step's own sensing, as its vision sensor
decides a pair (:meth:`secrun.sim.sensing.Sensing.vision_touching`: contact, nearer than the margin with
nothing between, content inside its container), whatever sensor the action gives the pair's row; hidden is
the step's ray check (:attr:`Sensing.hidden`). Every other pair (a task's unbound objects, the hand of a
held-tool scene) is judged the same way from the world's contact sensors (one per such pair,
:mod:`secrun.sim.contact_sensors`): in contact but not through a third object, or closer than the step's
``contact_margin`` with no third object across the gap (:mod:`secrun.sim.nearness`, any other object
counting as third); content touches its container and the hand while the TCP is inside it. An object no
step binds now is absent as for a step's own (:class:`secrun.sim.visibility.Visibility`: covered, or out of
the camera's view; what the hand carries hides it only by enclosing it), checked every :data:`RAY_PERIOD`
reads and at once when a pair changes; the hand and the table are never absent.

Cost: :meth:`SceneReader.relations` runs before every tick (a trace is written at each change); it reads
the step's vision relations, the contact sensors of the other pairs and, only when there are other pairs,
their geoms' boxes, with ``mj_geomDistance`` only for pairs that come within the margin without touching.
Poses and the wrench are read only for a snapshot.
"""

from __future__ import annotations

from dataclasses import dataclass
from itertools import combinations
from typing import TYPE_CHECKING

import mujoco
import numpy as np

from secrun.sim.bodies import subtree_geoms
from secrun.sim.contact_sensors import PADS
from secrun.sim.nearness import Between
from secrun.sim.objects import SceneObject
from secrun.sim.sensing import PAIR_INDEX, ROLES
from secrun.sim.visibility import Visibility
from secrun.sim.world import MujocoWorld
from secrun.spec import Role

if TYPE_CHECKING:
    from secrun.sim.task_scene import TaskWorld

#: The name the robot's hand goes by when it plays no role (a held-tool scene).
HAND = "hand"
#: Reads between two ray checks of the objects no step binds (the step's sensing checks its own).
RAY_PERIOD = 5


@dataclass(frozen=True)
class SceneState:
    """The scene at one moment.

    Attributes:
        poses: per object (:attr:`SceneReader.names` order), body position [m] and quaternion (w, x, y, z),
            one row of seven.
        tool: the working point (the TCP, or a held tool's tip): position [m] and quaternion, seven values.
        wrench: what the environment applies to the hand, world frame: force [N] and torque [Nm] about the
            wrist sensor, the gripper's weight removed (:meth:`secrun.sim.robot.Robot.environment_wrench`).
        touching: the pairs of object names in contact, each pair and the list sorted.
        absent: the names of the objects hidden from the camera, sorted.
    """

    poses: np.ndarray
    tool: np.ndarray
    wrench: np.ndarray
    touching: tuple[tuple[str, str], ...]
    absent: tuple[str, ...]


@dataclass(frozen=True)
class _Objects:
    """What the reader reads a world by: its objects by name (in trace order), the contact sensors of pairs
    of them (and of each pad with them) by names, each content's container, and the world's model, state and
    camera."""

    model: mujoco.MjModel
    data: mujoco.MjData
    camera: int
    objects: dict[str, SceneObject]
    sensors: dict[tuple[str, str], int]
    containers: dict[str, str]
    hand: str


def _scene_objects(world: MujocoWorld) -> _Objects:
    """A single action's world: its scene's bound objects in role order, then the hand of a held tool."""
    built = world.built
    objects = {built.objects[role].name: built.objects[role] for role in ROLES if role in built.objects}
    name = {role: obj.name for role, obj in built.objects.items()}
    tool = built.objects.get(Role.TOOL)
    hand = name.get(Role.TOOL, HAND)
    sensors = {
        (first if first in PADS else name[Role(first)], name[second]): adr
        for (first, second), adr in built.contact_sensors.items()
    }
    if tool is None or tool.kind != "hand":
        hand = HAND if HAND not in objects else built.robot.description.gripper.body
        body = built.robot.hand_body
        objects[hand] = SceneObject(
            Role.TOOL,
            hand,
            body,
            subtree_geoms(built.model, body, colliding=True),
            "box",
            np.array(built.robot.description.gripper.bounds),
            kind="hand",
        )
        sensors |= {(hand, name[role]): adr for role, adr in built.hand_sensors.items()}
    bound = built.scene.objects.bound()
    containers = {
        name[role]: name[spec.inside]
        for role, spec in bound.items()
        if role in name and spec.inside is not None and spec.inside in name
    }
    return _Objects(built.model, built.data, built.camera, objects, sensors, containers, hand)


def _task_objects(world: TaskWorld) -> _Objects:
    """A task's world: every task object, the hand and the table first."""
    scene = world.task.scene.objects
    containers = {n: scene[n].inside for n, o in world.objects.items() if o.kind == "content"}
    return _Objects(
        world.model,
        world.data,
        world.camera,
        dict(world.objects),
        dict(world.contact_sensors),
        {n: c for n, c in containers.items() if c is not None},
        HAND,
    )


class SceneReader:
    """Reads :class:`SceneState` of a world over all its objects, step by step, and the relations alone
    cheaply, tick after tick.

    Args:
        world: a single action's settled world (its one step begun here), or a task's world
            (:class:`secrun.sim.task_scene.TaskWorld`; :meth:`begin` each step).

    Attributes:
        names: every object, hand and table included (the trace header's ``objects``).
        bindings: role → object name as the header binds them: a single action's (None: unbound), none for
            a task (it binds them per step).
        pairs: every pair of objects, as index pairs into ``names`` (``combinations`` order).
    """

    def __init__(self, world: MujocoWorld | TaskWorld) -> None:
        single = isinstance(world, MujocoWorld)
        found = _scene_objects(world) if isinstance(world, MujocoWorld) else _task_objects(world)
        self._model, self._data, self._camera = found.model, found.data, found.camera
        self.names: tuple[str, ...] = tuple(found.objects)
        self.pairs: tuple[tuple[int, int], ...] = tuple(combinations(range(len(self.names)), 2))
        self.bindings: dict[str, str | None] = {role.value: None for role in ROLES}
        if single:
            for role, obj in world.built.objects.items():
                self.bindings[role.value] = obj.name
        self._pair_of = {pair: k for k, pair in enumerate(self.pairs)}  # looked up in every read
        index = {name: i for i, name in enumerate(self.names)}
        self._index = index
        self._hand = index[found.hand]
        objects = [found.objects[n] for n in self.names]
        self._objects = objects
        self._bodies = np.array([o.body for o in objects], dtype=np.int64)
        self._content = [i for i, o in enumerate(objects) if o.name in found.containers]
        self._container = {i: index[found.containers[self.names[i]]] for i in self._content}
        # Per pair, its contact sensor's address, in whichever order it was built (-1: none, content).
        sensors = found.sensors
        self._adr = np.array(
            [
                sensors.get((self.names[a], self.names[b]), sensors.get((self.names[b], self.names[a]), -1))
                for a, b in self.pairs
            ],
            dtype=np.int64,
        )
        pads = [[sensors.get((pad, n), -1) for n in self.names] for pad in PADS]
        self._pads = np.array(pads, dtype=np.int64)
        self._members = {i: np.array(o.geoms, dtype=np.int64) for i, o in enumerate(objects) if o.geoms}
        self._between: Between | None = None
        self._step: MujocoWorld | None = None
        self._role_pairs = np.zeros(0, dtype=np.int64)
        self._role_rows = np.zeros(0, dtype=np.int64)
        self._free_pairs: list[int] = []  # the sensed pairs the step's sensing does not judge
        self._free_adr = np.zeros(0, dtype=np.int64)
        self._role_objects: dict[int, int] = {}
        self._visibility: list[tuple[Visibility, list[int]]] = []
        self._absent = np.zeros(len(self.names), dtype=bool)
        self._last: np.ndarray | None = None
        self._reads = 0
        if single:
            self.begin(world)

    @property
    def world(self) -> MujocoWorld | None:
        """The current step's world (None before the first :meth:`begin`)."""
        return self._step

    def begin(self, step: MujocoWorld) -> None:
        """The step whose sensing judges its role pairs from now on; the others are judged here."""
        self._step = step
        index = self._index
        role_object = {r: index[obj.name] for r, obj in step.built.objects.items()}
        self._role_objects = {index[obj.name]: ROLES.index(r) for r, obj in step.built.objects.items()}
        rows = {}
        for row, (a, b) in enumerate(PAIR_INDEX):
            ra, rb = ROLES[int(a)], ROLES[int(b)]
            if ra in role_object and rb in role_object:
                rows[tuple(sorted((role_object[ra], role_object[rb])))] = row
        self._role_pairs = np.array([k for k, p in enumerate(self.pairs) if p in rows], dtype=np.int64)
        self._role_rows = np.array([rows[p] for p in self.pairs if p in rows], dtype=np.int64)
        self._free_pairs = [k for k, p in enumerate(self.pairs) if p not in rows and self._adr[k] >= 0]
        self._free_adr = self._adr[self._free_pairs]
        # Gaps and contacts between every two objects, with any other object between them.
        self._between = (
            Between(self._model, self._members, step.sensing.thresholds.contact_margin)
            if self._free_pairs
            else None
        )
        if self._between is not None:
            # Each object's geoms are one run of rows of the boxes, in member order: one reduce per bound.
            rows = [self._between.rows(i) for i in self._members]
            self._box_objects = np.array(list(self._members), dtype=np.int64)
            self._box_starts = np.array([r[0] for r in rows], dtype=np.int64)
            self._box_end = int(rows[-1][-1]) + 1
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
            self._visibility.append((Visibility(self._model, self._camera, slots, 1), group))
        self._reads = 0

    def relations(self) -> np.ndarray:
        """Touching per pair (``pairs`` order), then hidden per object: what a change is judged on."""
        step = self._step
        assert step is not None, "begin(step) first"
        data = self._data
        touching = np.zeros(len(self.pairs), dtype=bool)
        between = self._between
        if between is not None:
            found = data.sensordata[self._free_adr] > 0
            touching[self._free_pairs] = found
            # The objects' boxes only when some pair is not in contact (its gap is looked at).
            low, high = (
                self._object_boxes(*between.boxes(data, self._reads)) if not found.all() else (None, None)
            )
            for k in self._free_pairs:
                a, b = self.pairs[k]
                if touching[k]:
                    touching[k] = not between.through(data, a, b, self._reads)
                elif (np.maximum(low[b] - high[a], low[a] - high[b]) < between.margin).all():  # type: ignore[index]
                    touching[k] = between.near(data, a, b, self._reads)
        for i in self._content:
            touching[self._pair(i, self._container[i])] = True
            touching[self._pair(i, self._hand)] = self._objects[i].contains(
                data, data.site_xpos[step.built.robot.tcp_site]
            )
        if self._role_pairs.size:
            touching[self._role_pairs] = step.sensing.vision_touching(data)[self._role_rows]
        if self._visibility:
            changed = self._last is None or not np.array_equal(touching, self._last)
            if changed or self._reads % RAY_PERIOD == 0:
                self._cast(data)
            self._last = touching
        self._reads += 1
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
        data = self._data
        relations = self.relations() if relations is None else relations
        pos, quat = step.tool_pose()
        wrench = step.built.robot.environment_wrench(data)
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
        adr = self._pads[:, self._index[obj.name]]
        return bool((adr >= 0).all() and (data.sensordata[adr] > 0).all())

    def _object_boxes(self, lo: np.ndarray, hi: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Per object, the world box around its geoms' boxes ``lo``, ``hi`` (empty for content)."""
        low = np.full((len(self.names), 3), np.inf)
        high = np.full((len(self.names), 3), -np.inf)
        end, starts = self._box_end, self._box_starts
        low[self._box_objects] = np.minimum.reduceat(lo[:end], starts)
        high[self._box_objects] = np.maximum.reduceat(hi[:end], starts)
        return low, high


def scene_state(
    names: tuple[str, ...],
    pairs: tuple[tuple[int, int], ...],
    bodies: np.ndarray,
    relations: np.ndarray,
    data: mujoco.MjData,
    tool: np.ndarray,
    wrench: np.ndarray,
) -> SceneState:
    """The :class:`SceneState` of objects ``names`` (their ``bodies``) from their relations (touching per
    pair of ``pairs``, then hidden per object), the working point and the wrench."""
    touching, absent = relations[: len(pairs)], relations[len(pairs) :]
    return SceneState(
        poses=np.concatenate((data.xpos[bodies], data.xquat[bodies]), axis=1),
        tool=tool,
        wrench=wrench,
        touching=tuple(
            sorted(
                tuple(sorted((names[a], names[b])))  # type: ignore[misc]
                for (a, b), on in zip(pairs, touching, strict=True)
                if on
            )
        ),
        absent=tuple(sorted(n for n, hidden in zip(names, absent, strict=True) if hidden)),
    )


__all__ = ("HAND", "RAY_PERIOD", "SceneReader", "SceneState", "scene_state")
