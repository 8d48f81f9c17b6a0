"""The whole scene at one moment, for traces (docs/trace.md): every object's pose, the tool's working point,
the wrist wrench, which objects touch and which the camera cannot see.

The objects are the scene's bound objects in role order (tool, obj1, obj2, place), then the robot's hand,
named :data:`HAND`, when the tool is a held tool (the hand is then no role, but it is in the scene).
Touching is decided for *every* pair of them as the vision sensor decides a pair
(:meth:`secrun.sim.sensing.Sensing.vision_touching`: contact, nearer than the margin with nothing between,
content inside its container), whatever sensor the action gives the pair's row; the hand of a held-tool
scene touches what its geoms are in contact with (from ``data.contact``, one numpy pass). Hidden objects are
the ray check's (:attr:`Sensing.hidden`); the hand is never hidden.

Cost: :meth:`SceneReader.relations` runs before every tick (a trace is written at each change); it reads
the contact sensors, the contact array and the bounding-sphere test once, and ``mj_geomDistance`` only for
pairs that come within the margin without touching. Poses and the wrench are read only for a snapshot.
"""

from __future__ import annotations

from dataclasses import dataclass
from itertools import combinations

import mujoco
import numpy as np

from secrun.sim.bodies import subtree_geoms
from secrun.sim.sensing import PAIR_INDEX, ROLES
from secrun.sim.world import MujocoWorld

#: The name the robot's hand goes by when it plays no role (a held-tool scene).
HAND = "hand"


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


class SceneReader:
    """Reads :class:`SceneState` from a settled world, and the relations alone cheaply, tick after tick.

    Attributes:
        names: every scene object, hand and table included (bound objects in role order, then the hand).
        bindings: role → object name, None for a role the scene leaves unbound.
        pairs: every pair of objects, as index pairs into ``names`` (``combinations`` order).
    """

    def __init__(self, world: MujocoWorld) -> None:
        self.world = world
        built, sensing = world.built, world.sensing
        model = built.model
        self.bindings: dict[str, str | None] = {
            role.value: (built.objects[role].name if role in built.objects else None) for role in ROLES
        }
        of_role = {i: role for i, role in enumerate(ROLES) if role in built.objects}
        names = [built.objects[role].name for role in of_role.values()]
        bodies = [built.objects[role].body for role in of_role.values()]
        role_object = {r: j for j, r in enumerate(of_role)}  # role index -> object index
        tool = built.objects.get(ROLES[0])
        self._hand: int | None = None
        owner = np.full(model.ngeom, -1, dtype=np.int64)
        if tool is None or tool.kind != "hand":
            self._hand = len(names)
            gripper = built.robot.hand_body
            names.append(HAND if HAND not in names else built.robot.description.gripper.body)
            bodies.append(gripper)
            owner[list(subtree_geoms(model, gripper, colliding=True))] = self._hand
            for j, role in enumerate(of_role.values()):
                owner[list(built.objects[role].geoms)] = j
        self.names: tuple[str, ...] = tuple(names)
        self._bodies = np.array(bodies, dtype=np.int64)
        self._owner = owner
        self.pairs: tuple[tuple[int, int], ...] = tuple(combinations(range(len(names)), 2))
        # Where each pair's value comes from: a role pair's row of vision_touching, or the hand's contacts.
        rows = {
            tuple(sorted((role_object[int(a)], role_object[int(b)]))): row
            for row, (a, b) in enumerate(PAIR_INDEX)
            if int(a) in role_object and int(b) in role_object
        }
        self._role_pairs = np.array([k for k, p in enumerate(self.pairs) if p in rows], dtype=np.int64)
        self._role_rows = np.array([rows[p] for p in self.pairs if p in rows], dtype=np.int64)
        self._hand_pairs = np.array([k for k, p in enumerate(self.pairs) if self._hand in p], dtype=np.int64)
        self._hand_other = np.array([p[0] for p in self.pairs if self._hand in p], dtype=np.int64)
        self._role_of_object = np.array(list(of_role), dtype=np.int64)
        self._absent = np.zeros(len(names), dtype=bool)
        self._sensing = sensing

    def relations(self) -> np.ndarray:
        """Touching per pair (``pairs`` order), then hidden per object: what a change is judged on."""
        data = self.world.data
        touching = np.zeros(len(self.pairs), dtype=bool)
        touching[self._role_pairs] = self._sensing.vision_touching(data)[self._role_rows]
        if self._hand is not None and self._hand_pairs.size:
            found = self._owner[data.contact.geom[: data.ncon]]
            hand = self._hand
            theirs = np.concatenate((found[found[:, 0] == hand, 1], found[found[:, 1] == hand, 0]))
            touching[self._hand_pairs] = np.isin(self._hand_other, theirs)
        absent = self._absent.copy()
        absent[: len(self._role_of_object)] = self._sensing.hidden[self._role_of_object]
        return np.concatenate((touching, absent))

    def read(self, relations: np.ndarray | None = None) -> SceneState:
        """The scene now; ``relations`` (from :meth:`relations`, this tick) spares reading them again."""
        world = self.world
        relations = self.relations() if relations is None else relations
        pos, quat = world.tool_pose()
        tool = np.concatenate((pos, quat))
        wrench = world.built.robot.environment_wrench(world.data)
        return scene_state(self.names, self.pairs, self._bodies, relations, world.data, tool, wrench)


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


__all__ = ("HAND", "SceneReader", "SceneState", "scene_state")
