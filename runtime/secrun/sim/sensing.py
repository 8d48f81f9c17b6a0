"""Sensors to relations: the six SEC relations R1..R6 as the robot's sensors see them.

Each relation is decided by the sensor its action file names, a sensor kind of :mod:`secrun.sim.sensors`,
one file each (``tactile``, ``vision``, ``force``, ``position``), whose docstring says what its T means:
when sensing starts, each row's kind gives it a per-tick test, and every tick calls the six tests with no
dispatch over kinds. Only a kind that ``sees`` (vision) reads **A** for an object the scene camera cannot
see (:mod:`secrun.sim.visibility`); touch, force and proprioception never do. Content (a liquid, which
never collides) is decided as content whatever the sensor (:mod:`secrun.sim.sensors._content`). Roles the
action leaves unused or the scene leaves unbound read A.

Cost: touching flags come from MuJoCo contact sensors the scene builder adds (one per role pair and pad ×
role, evaluated in C inside ``mj_step``), read with the touch sensors in one gather of ``sensordata``; no
Python loop over ``data.contact``. The six rows are then decided on Python floats and bools, not numpy:
on arrays of four bodies and six pairs a numpy call costs a microsecond or more whatever it computes (and
far more the first time after a control period of physics has cooled the caches), a float comparison tens
of nanoseconds. Exact distances (``mj_geomDistance``) only for pairs whose bounding spheres, then geom
boxes, come within the margin without touching; the ray casts that decide hiddenness
(:mod:`secrun.sim.visibility`) run every ``hidden_every`` ticks. A row's test is a closure its kind made at
the start with its sensor addresses, thresholds and objects bound in: one Python call per row and tick.
"""

from __future__ import annotations

import mujoco
import numpy as np

from secrun.sim.bodies import TABLE_TOP
from secrun.sim.contact_sensors import PADS
from secrun.sim.nearness import Between
from secrun.sim.objects import SceneObject
from secrun.sim.pair_bounds import PairBounds
from secrun.sim.push_latch import FORCE_MEMORY, FORCE_RELEASE, FORCE_TIME_CONSTANT
from secrun.sim.scene import BuiltScene
from secrun.sim.sensors import KINDS, ROLES, Decide
from secrun.sim.sensors._content import CONTENT_HYSTERESIS, ContentRelation
from secrun.sim.visibility import Visibility
from secrun.spec import PAIRS, Contact, RelationValue, Role, Sensor, Thresholds

N, T, A = RelationValue.N, RelationValue.T, RelationValue.A
_INDEX = {role: i for i, role in enumerate(ROLES)}
#: Role indices of the six pairs, row order R1..R6.
PAIR_INDEX = np.array([(_INDEX[a], _INDEX[b]) for a, b in PAIRS])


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

    What the sensor kinds' deciders (:mod:`secrun.sim.sensors`) read of it: ``objects``, ``hand``,
    ``content`` (the content roles), ``members`` (per role with geoms, its geoms), ``row_sensor`` (per row,
    where this tick's read holds its pair's contact sensor, None for none), ``pad_sensor`` (per pad and
    role, the same for the pad's), ``touch_at`` (where it holds the two touch sensors), ``inside`` (per
    row, it reads ``inside``), ``between`` and ``bounds`` (nearness), ``ticks`` (``sense()`` calls so far)
    and ``far`` (this tick's far rows of the pair bounds, once a decider computed them, else None);
    :meth:`working_point`.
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
        self.touch_at = (len(adr), len(adr) + 1)
        sensor_of: dict[tuple[int, int], int] = {}
        pad_of_role: list[list[int | None]] = [[None] * 4, [None] * 4]
        for k, (first, second) in enumerate(built.contact_sensors):
            b = _INDEX[second]
            if first in PADS:
                pad_of_role[PADS.index(first)][b] = k
            else:
                a = _INDEX[Role(first)]
                sensor_of[a, b] = sensor_of[b, a] = k
        self.row_sensor = [sensor_of.get((int(a), int(b))) for a, b in PAIR_INDEX]
        self.pad_sensor = pad_of_role
        self.content = [i for i, obj in enumerate(self.objects) if obj is not None and obj.kind == "content"]
        # Per role: its colliding geoms; and the cheap first test of nearness, which grows the hand's bound by
        # what the fingers can still open.
        self.members = {
            i: np.array(o.geoms, dtype=np.int64) for i, o in enumerate(self.objects) if o and o.geoms
        }
        opening = max(0.0, self.robot.max_opening - self.robot.opening(built.data)) / 2 if self.hand else 0.0
        self.bounds = PairBounds(
            model, built.data, self.objects, self.members, opening, self.thresholds.contact_margin
        )
        # Touching beyond MuJoCo's contacts: gaps within the margin, contacts through a third role (or the
        # table, a role or not: under two boxes either side of a wall, it closes the gap below the wall).
        table = np.array([model.geom(TABLE_TOP).id])
        unbound = not any(np.isin(table, g).any() for g in self.members.values())
        margin = self.thresholds.contact_margin
        self.between = Between(model, self.members, margin, table if unbound else None)
        # What the camera sees, checked every hidden_every ticks.
        self.visibility = Visibility(model, built.camera, self.objects, hidden_every)
        self.ticks = 0  # sense() calls so far (never reset: it keys the per-tick caches)
        self.far: list[bool] | None = None  # this tick's far rows, once a row needed them
        # Rows whose T means "the first is inside the second" ([variable, vision, inside]).
        specs = action.relations.rows() if action is not None else ()
        self.inside = [bool(specs) and specs[row].contact is Contact.INSIDE for row in range(6)]
        self._content_relation = ContentRelation(self)
        # Per row its test, fixed for the whole run: none for a row with an absent role (it reads A whatever
        # the sensors say), content's for a row with a content role, else its sensor kind's.
        self._deciders: list[tuple[int, Decide]] = []
        content_rows = []
        for row, (a, b) in enumerate(PAIR_INDEX.tolist()):
            if not (self.present[a] and self.present[b]):
                continue
            if a in self.content or b in self.content:
                content_rows.append(row)
                self._deciders.append((row, self._content_relation.decider(a, b)))
            else:
                self._deciders.append((row, KINDS[sensors[row]].decider(self, row, a, b)))
        # The rows vision_touching decides by content, and those between two solids (nearness may count).
        self._content_rows = content_rows
        self._solid_rows = [
            row for row, (a, b) in enumerate(PAIR_INDEX.tolist()) if a in self.members and b in self.members
        ]
        # Only the camera can fail to see: touch, force and proprioception never read an object absent.
        self._seen = [KINDS[sensor].sees for sensor in sensors]
        self._last_seen: list[bool | None] | None = None
        self._vision_rows = [row for row in range(6) if self._seen[row]]
        decided = {row for row, _ in self._deciders}
        self._vision_pairs = [
            (row, int(a), int(b))
            for row, (a, b) in enumerate(PAIR_INDEX)
            if row in decided and self._seen[row]
        ]
        # ... and for vision_touching: per row its roles, and which roles are there.
        self._pair_roles = [(int(a), int(b)) for a, b in PAIR_INDEX]
        self._present = [bool(p) for p in self.present]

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
        pads = self.pad_sensor
        carried = None
        for role in (1, 2):  # what the hand carries: the role (obj1 or obj2) both pads touch now
            left, right = pads[0][role], pads[1][role]
            if left is not None and right is not None and read[left] > 0 and read[right] > 0:
                carried = role
                break
        hidden = self.visibility.update(data, carried)
        self.ticks += 1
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
        self.far = None
        out: list[bool | None] = [None] * 6
        for row, decide in self._deciders:
            out[row] = decide(data, read)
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
        present, row_sensor = self._present, self.row_sensor
        out = [
            k is not None and found[k] > 0 and present[a] and present[b]
            for k, (a, b) in zip(row_sensor, self._pair_roles, strict=True)
        ]
        for row in self._content_rows:
            a, b = self._pair_roles[row]
            out[row] = self._content_relation(data, a, b)
        far: list[bool] | None = None
        between, ticks = self.between, self.ticks
        for row in self._solid_rows:
            a, b = self._pair_roles[row]
            if out[row]:
                out[row] = not between.through(data, a, b, ticks)
            else:
                if far is None:
                    far = self.bounds.far_rows(data)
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

    def working_point(self, data: mujoco.MjData) -> np.ndarray:
        """The TCP, or a held tool's tip: what the position relation and the traces follow [m]."""
        tool = self.objects[0]
        if tool is not None and self.held:
            return tool.tip(data)
        return data.site_xpos[self.robot.tcp_site].copy()


__all__ = (
    "CONTENT_HYSTERESIS",
    "FORCE_MEMORY",
    "FORCE_RELEASE",
    "FORCE_TIME_CONSTANT",
    "PAIR_INDEX",
    "ROLES",
    "Sensing",
)
