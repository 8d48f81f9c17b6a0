"""Sensors to relations: the six SEC relations R1..R6 as the robot's sensors see them.

Each relation is decided by the sensor its action file names:

- **tactile**: a pad's touch sensor reads more than ``touch_force`` *and* that pad is in contact with the
  role's object. A held tool has no touch sensor of its own (the pads always touch it), so for a held tool
  tactile means its own geoms are in contact.
- **vision**: the two objects are in contact, not through a third object, or closer than ``contact_margin``
  with nothing between them (:mod:`secrun.sim.nearness`: a cube on a container's floor is not touching the
  table under it, however thin the floor, nor what stands outside a wall it leans on); with
  ``inside`` (``[variable, vision, inside]``) only when the first is inside the second (within its opening
  and down in it, not on its rim or against its outer wall); **A** when either is covered
  (:mod:`secrun.sim.visibility`; only vision reads A, touch, force and proprioception do not): rays from
  the scene camera to nine points inside the object find fewer than half of them in its view (it looks
  elsewhere), or find them behind other objects and so do the views from around it (something stands
  over it). The arm, the hand, a held tool and what the hand carries hide nothing, but for a carried
  cover lowered over the object. Content is seen exactly when its container is.
- **force**: the wrist force, with the gripper's own weight removed, pushes back along the pair's axis (up
  for the place, from the object toward the tool otherwise) by more than ``force``, while the tool touches
  that object. The gate is needed because the wrist cannot tell *which* object pushes. The push is
  low-pass filtered (20 ms) and released only below half the threshold, so an impact's bounce is one touch
  (:mod:`secrun.sim.push_latch`).
- **position**: proprioception: the tool's working point (TCP, or a held tool's tip) lies inside the
  object's bounding box grown by ``contact_margin`` (a pair without the tool is decided as by vision).

Content (a liquid, which never collides) is T with its container while it lies inside it, and T with the
tool while the working point is inside the volume. Roles the action leaves unused or the scene leaves
unbound read A.

Cost: touching flags come from MuJoCo contact sensors the scene builder adds (one per role pair and pad ×
role, evaluated in C inside ``mj_step``), read with the touch sensors in one gather of ``sensordata``; no
Python loop over ``data.contact``. The six rows are then decided on Python floats and bools, not numpy:
on arrays of four bodies and six pairs a numpy call costs a microsecond or more whatever it computes (and
far more the first time after a control period of physics has cooled the caches), a float comparison tens
of nanoseconds. Exact distances (``mj_geomDistance``) only for pairs whose bounding spheres, then geom
boxes, come within the margin without touching; the ray casts that decide hiddenness
(:mod:`secrun.sim.visibility`) run every ``hidden_every`` ticks.
"""

from __future__ import annotations

from enum import Enum

import mujoco
import numpy as np

from secrun.sim.bodies import TABLE_TOP
from secrun.sim.contact_sensors import PADS
from secrun.sim.nearness import Between
from secrun.sim.objects import SceneObject
from secrun.sim.pair_bounds import PairBounds
from secrun.sim.push_latch import FORCE_MEMORY, FORCE_RELEASE, FORCE_TIME_CONSTANT, PushLatch
from secrun.sim.scene import BuiltScene
from secrun.sim.visibility import Visibility
from secrun.spec import PAIRS, Contact, RelationValue, Role, Sensor, Thresholds

N, T, A = RelationValue.N, RelationValue.T, RelationValue.A
ROLES: tuple[Role, ...] = (Role.TOOL, Role.OBJ1, Role.OBJ2, Role.PLACE)
_INDEX = {role: i for i, role in enumerate(ROLES)}
#: Once a held tool's tip is in a liquid, it counts as in until it is this far out of the volume [m]: a tip
#: stirring along the surface or the wall would otherwise flick out and in for a single sample, which a
#: sensor's burst of noise beside it turns into a debounced exit.
CONTENT_HYSTERESIS = 0.002
#: Role indices of the six pairs, row order R1..R6.
PAIR_INDEX = np.array([(_INDEX[a], _INDEX[b]) for a, b in PAIRS])


class _How(Enum):
    """How one relation is decided (fixed per row when sensing starts)."""

    ABSENT = "absent"
    PADS = "pads"
    CONTACT = "contact"
    CONTENT = "content"
    POSITION = "position"
    VISION = "vision"
    FORCE = "force"


class Sensing:
    """Decides the six relations of one built scene, tick after tick.

    Attributes:
        built: the scene. thresholds: the action's thresholds. sensors: the sensor of each row R1..R6.
        hidden: per role, True when the last ray check found it absent (covered, or out of the camera's view).
        ray_owner, ray_blocked: per ray of the last check, the role it looks at and whether it was blocked
            (out of view, or another object's geom first).
        hidden_every: ticks (``sense()`` calls) between ray checks; :meth:`reset_rays` brings the next one
            forward.
        visibility: the ray casts behind ``hidden``, ``ray_owner``, ``ray_blocked`` and ``hidden_every``
            (:class:`secrun.sim.visibility.Visibility`).
    """

    def __init__(
        self,
        built: BuiltScene,
        thresholds: Thresholds | None = None,
        sensors: tuple[Sensor, ...] | None = None,
        hidden_every: int = 5,
    ) -> None:
        """Precomputes the lookup tables.

        Args:
            built: the scene, from :func:`secrun.sim.scene.build_scene`.
            thresholds: default: the scene's action's, else the defaults.
            sensors: the sensor of each relation R1..R6; default: the scene's action's (vision without one).
            hidden_every: ray-cast period in ticks (1: every call); 5 ticks of 20 ms check ten times a
                second, faster than a person lifts a cover, at a fifth of the cost of checking every tick.
        """
        action = built.action
        self.built = built
        self.model, self.robot = built.model, built.robot
        self.thresholds = thresholds or (action.thresholds if action is not None else Thresholds())
        if sensors is None:
            sensors = tuple(s.sensor for s in action.relations.rows()) if action else (Sensor.VISION,) * 6
        self.sensors = sensors
        model = self.model
        used = [role in built.objects and (action is None or action.roles.used(role)) for role in ROLES]
        self.present = np.array(used)
        self.objects: list[SceneObject | None] = [
            built.objects.get(r) if u else None for r, u in zip(ROLES, used, strict=True)
        ]
        tool = self.objects[0]
        self.hand = tool is not None and tool.kind == "hand"
        self.held = tool is not None and tool.held
        # The scene's contact sensors (evaluated in C by mj_step), scattered into role x role and pad x role.
        adr, flat, flat_of, pad_flat, pad_of = [], [], [], [], []
        for (first, second), address in built.contact_sensors.items():
            b = _INDEX[second]
            if first in PADS:
                pad_flat.append(4 * PADS.index(first) + b)
                pad_of.append(len(adr))
            else:
                a = _INDEX[Role(first)]
                flat += [4 * a + b, 4 * b + a]
                flat_of += [len(adr), len(adr)]
            adr.append(address)
        self._found_adr = np.array(adr, dtype=np.int64)
        self._found_flat, self._found_of_flat = (
            np.array(flat, dtype=np.int64),
            np.array(flat_of, dtype=np.int64),
        )
        self._pad_flat, self._pad_of_flat = (
            np.array(pad_flat, dtype=np.int64),
            np.array(pad_of, dtype=np.int64),
        )
        self.touch_adr = np.array([self.robot.left_touch_adr, self.robot.right_touch_adr])
        # What sense() reads of sensordata, in one gather turned into Python floats (a numpy call costs a
        # microsecond or more whatever it computes, a float comparison a few tens of nanoseconds): the
        # contact sensors in ``adr`` order, then the two touch sensors. Per row the position of its pair's
        # sensor (None: no sensor, never in contact), per pad and role the position of its sensor.
        self._read_adr = np.concatenate((self._found_adr, self.touch_adr)).astype(np.int64)
        self._touch_at = (len(adr), len(adr) + 1)
        sensor_of: dict[tuple[int, int], int] = {}
        pad_of_role: list[list[int | None]] = [[None] * 4, [None] * 4]
        for k, (first, second) in enumerate(built.contact_sensors):
            b = _INDEX[second]
            if first in PADS:
                pad_of_role[PADS.index(first)][b] = k
            else:
                a = _INDEX[Role(first)]
                sensor_of[a, b] = sensor_of[b, a] = k
        self._row_sensor = [sensor_of.get((int(a), int(b))) for a, b in PAIR_INDEX]
        self._pad_sensor = pad_of_role
        self.content = [i for i, obj in enumerate(self.objects) if obj is not None and obj.kind == "content"]
        # Per role: its colliding geoms; and the cheap first test of nearness, which grows the hand's bound by
        # what the fingers can still open.
        self._members = {
            i: np.array(o.geoms, dtype=np.int64) for i, o in enumerate(self.objects) if o and o.geoms
        }
        opening = max(0.0, self.robot.max_opening - self.robot.opening(built.data)) / 2 if self.hand else 0.0
        self._bounds = PairBounds(
            model, built.data, self.objects, self._members, opening, self.thresholds.contact_margin
        )
        # Touching beyond MuJoCo's contacts: gaps within the margin, contacts through a third role (or the
        # table, a role or not: under two boxes either side of a wall, it closes the gap below the wall).
        table = np.array([model.geom(TABLE_TOP).id])
        unbound = not any(np.isin(table, g).any() for g in self._members.values())
        margin = self.thresholds.contact_margin
        self._between = Between(model, self._members, margin, table if unbound else None)
        # What the camera sees, checked every hidden_every ticks.
        self.visibility = Visibility(model, built.camera, self.objects, hidden_every)
        self._ticks = 0  # sense() calls so far (never reset: it keys the per-tick caches)
        self._push = PushLatch()
        self._tip_in: dict[int, bool] = {}  # content role -> the tool's tip was in it at the last reading
        self._plan = [self._how(row, int(a), int(b)) for row, (a, b) in enumerate(PAIR_INDEX)]
        # The rows a sensor decides (an absent role's row reads A whatever the sensors say).
        self._decided = [
            (row, how, a, b) for row, (how, a, b) in enumerate(self._plan) if how is not _How.ABSENT
        ]
        # The rows vision_touching decides by content, and those between two solids (nearness may count).
        self._content_rows = [row for row, (how, _, _) in enumerate(self._plan) if how is _How.CONTENT]
        self._solid_rows = [
            row for row, (_, a, b) in enumerate(self._plan) if a in self._members and b in self._members
        ]
        # Only the camera can fail to see: touch, force and proprioception never read an object absent.
        self._seen = [sensor is Sensor.VISION for sensor in sensors]
        # Rows whose T means "the first is inside the second" ([variable, vision, inside]).
        specs = action.relations.rows() if action is not None else ()
        self._inside = [bool(specs) and specs[row].contact is Contact.INSIDE for row in range(6)]
        self._last_seen: list[bool | None] | None = None
        self._vision_rows = [row for row in range(6) if self._seen[row]]
        self._vision_pairs = [(row, a, b) for row, how, a, b in self._decided if self._seen[row]]
        # Per decided row, as plain ints and flags for the per-tick loop: both roles have geoms (nearness
        # and "through" may count), and the row reads "inside".
        self._fast = [
            (row, how, a, b, a in self._members and b in self._members, self._inside[row])
            for row, how, a, b in self._decided
        ]
        # ... and for vision_touching: per row its roles, and which roles are there.
        self._pair_roles = [(int(a), int(b)) for a, b in PAIR_INDEX]
        self._present = [bool(p) for p in self.present]

    def _how(self, row: int, a: int, b: int) -> tuple[_How, int, int]:
        """How row ``row`` (roles ``a``, ``b``) is decided, fixed for the whole run."""
        sensor = self.sensors[row]
        if not (self.present[a] and self.present[b]):
            how = _How.ABSENT
        elif a in self.content or b in self.content:
            how = _How.CONTENT
        elif a == 0 and sensor is Sensor.TACTILE:
            how = _How.PADS if self.hand else _How.CONTACT
        elif a == 0 and sensor is Sensor.POSITION:
            how = _How.POSITION
        elif a == 0 and sensor is Sensor.FORCE:
            how = _How.FORCE
        else:
            how = _How.VISION
        return how, a, b

    # --- what the camera sees (secrun.sim.visibility) ---------------------------------------------------

    @property
    def hidden(self) -> np.ndarray:
        return self.visibility.hidden

    @property
    def ray_owner(self) -> np.ndarray:
        return self.visibility.ray_owner

    @property
    def ray_blocked(self) -> np.ndarray:
        return self.visibility.ray_blocked

    @property
    def hidden_every(self) -> int:
        return self.visibility.every

    @hidden_every.setter
    def hidden_every(self, ticks: int) -> None:
        self.visibility.every = max(1, ticks)

    def reset_rays(self) -> None:
        """Makes the next :meth:`sense` cast the rays, whatever the period: it judges hiddenness afresh
        (the start of a run must be checked on the scene as it is now, not on a ray check of earlier)."""
        self.visibility.reset()

    # --- one tick -------------------------------------------------------------------------------------

    def sense(self, data: mujoco.MjData | None = None) -> tuple[RelationValue, ...]:
        """The six relations R1..R6 now, undebounced (the monitor debounces)."""
        data = self.built.data if data is None else data
        read = data.sensordata[self._read_adr].tolist()
        pads = self._pad_sensor
        carried = None
        for role in (1, 2):  # what the hand carries: the role (obj1 or obj2) both pads touch now
            left, right = pads[0][role], pads[1][role]
            if left is not None and right is not None and read[left] > 0 and read[right] > 0:
                carried = role
                break
        hidden = self.visibility.update(data, carried)
        self._ticks += 1
        touching = self._touching(data, read)
        seen = [touching[row] for row in self._vision_rows]
        if seen != self._last_seen and not self.visibility.cast:
            # A vision relation changed: look again at once, so an object that vanished from view reads A
            # from the first sample, not as "apart" until the next periodic ray check.
            hidden = self.visibility.recast(data, carried)
        self._last_seen = seen
        out = [A if value is None else (T if value else N) for value in touching]
        for row, a, b in self._vision_pairs:
            if hidden[a] or hidden[b]:
                out[row] = A
        return tuple(out)

    def _touching(self, data: mujoco.MjData, read: list[float]) -> list[bool | None]:
        """Per row, whether its sensor says touching (None for a row whose role is absent), from this tick's
        sensor ``read`` (the contact sensors, then the touch sensors), in Python scalars."""
        far: list[bool] | None = None
        out: list[bool | None] = [None] * 6
        row_sensor = self._row_sensor
        between, ticks = self._between, self._ticks
        for row, how, a, b, solid, inside in self._fast:
            if how is _How.VISION or how is _How.FORCE:  # vision, or force gated by vision
                k = row_sensor[row]
                value = k is not None and read[k] > 0
                if solid:
                    if value:  # not through a third object (a floor it passed into for a moment)
                        value = not between.through(data, a, b, ticks)
                    else:
                        if far is None:
                            far = self._bounds.far_rows(data)
                        value = not far[row] and between.near(data, a, b, ticks)
                if how is _How.FORCE:
                    value = value and self._pushes(data, b)
                if value and inside:
                    holder, held = self.objects[b], self.objects[a]
                    value = holder is not None and held is not None and holder.holds(data, held)
            elif how is _How.PADS:
                force = self.thresholds.touch_force
                value = False
                for pad, at in enumerate(self._touch_at):
                    k = self._pad_sensor[pad][b]
                    if read[at] > force and k is not None and read[k] > 0:
                        value = True
            elif how is _How.CONTACT:
                k = row_sensor[row]
                value = k is not None and read[k] > 0
            elif how is _How.CONTENT:
                value = self._content_relation(data, a, b)
            else:  # position
                obj, margin = self.objects[b], self.thresholds.contact_margin
                value = obj is not None and obj.contains(data, self.working_point(data), margin)
            out[row] = value
        return out

    def vision_touching(self, data: mujoco.MjData | None = None) -> np.ndarray:
        """Per role pair R1..R6, touching as vision decides a pair, whatever sensor the action gives its row
        and without ``inside``: in contact (a held tool by its own geoms), or closer than ``contact_margin``
        with nothing in the gap, or content inside its container (the working point inside the content).
        False for a pair with an unbound role; hiddenness is :attr:`hidden`'s.

        Cheapest right after :meth:`sense` on the same state, whose geom boxes it shares: the traces'
        snapshots (:mod:`secrun.sim.scene_state`) read it so, before each tick.
        """
        data = self.built.data if data is None else data
        found = data.sensordata[self._found_adr].tolist()
        present, row_sensor = self._present, self._row_sensor
        out = [
            k is not None and found[k] > 0 and present[a] and present[b]
            for k, (a, b) in zip(row_sensor, self._pair_roles, strict=True)
        ]
        for row in self._content_rows:
            a, b = self._pair_roles[row]
            out[row] = self._content_relation(data, a, b)
        far: list[bool] | None = None
        between, ticks = self._between, self._ticks
        for row in self._solid_rows:
            a, b = self._pair_roles[row]
            if out[row]:
                out[row] = not between.through(data, a, b, ticks)
            else:
                if far is None:
                    far = self._bounds.far_rows(data)
                if not far[row]:
                    out[row] = between.near(data, a, b, ticks)
        return np.array(out)

    def contacts(self, data: mujoco.MjData) -> tuple[np.ndarray, np.ndarray]:
        """Role × role contact matrix (tool, obj1, obj2, place), and pad (left, right) × role contact, from
        the contact sensors."""
        found = data.sensordata[self._found_adr] > 0
        contact = np.zeros(16, dtype=bool)
        contact[self._found_flat] = found[self._found_of_flat]
        pads = np.zeros(8, dtype=bool)
        pads[self._pad_flat] = found[self._pad_of_flat]
        return contact.reshape(4, 4), pads.reshape(2, 4)

    def _pushes(self, data: mujoco.MjData, role: int) -> bool:
        """The wrist feels the object (or place) pushing back along the pair axis by more than ``force``."""
        # No payload: a held object's weight pulls down, so it never counts as the place pushing up.
        f_env = self.robot.environment_force(data)
        if role == _INDEX[Role.PLACE]:
            axis = np.array([0.0, 0.0, 1.0])
        else:
            obj = self.objects[role]
            assert obj is not None
            axis = self.working_point(data) - obj.position(data)
            norm = np.linalg.norm(axis)
            axis = axis / norm if norm > 1e-9 else np.array([0.0, 0.0, 1.0])
        # counted before the relations are read: this sense() call
        push = float(f_env @ axis)
        return self._push.pushing(role, self._ticks, float(data.time), push, self.thresholds.force)

    def working_point(self, data: mujoco.MjData) -> np.ndarray:
        """The TCP, or a held tool's tip: what the position relation and the traces follow [m]."""
        tool = self.objects[0]
        if tool is not None and self.held:
            return tool.tip(data)
        return data.site_xpos[self.robot.tcp_site].copy()

    def _content_relation(self, data: mujoco.MjData, a: int, b: int) -> bool:
        content, other = (a, b) if a in self.content else (b, a)
        volume, obj = self.objects[content], self.objects[other]
        assert volume is not None and obj is not None
        if other == 0:
            grow = CONTENT_HYSTERESIS if self._tip_in.get(content, False) else 0.0
            inside = volume.contains(data, self.working_point(data), grow)
            self._tip_in[content] = inside
            return inside
        if obj.kind == "container" and obj.inner_radius is not None:
            local = data.xmat[obj.body].reshape(3, 3).T @ (data.xpos[volume.body] - data.xpos[obj.body])
            return bool(np.hypot(local[0], local[1]) < obj.inner_radius and abs(local[2]) < obj.half_size[2])
        return False


__all__ = ("FORCE_MEMORY", "FORCE_RELEASE", "FORCE_TIME_CONSTANT", "PAIR_INDEX", "ROLES", "Sensing")
