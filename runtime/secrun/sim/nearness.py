"""Vision's touching of two objects, beyond "MuJoCo finds a contact": closer than the contact margin with
nothing between them, and not in contact only through a third object; and the cheap test before the gap's
that rules out the pairs surely farther apart. Shared by the six relations of a run
(:mod:`secrun.sim.sensing`) and the every-pair relations of a trace (:mod:`secrun.sim.scene_state`),
so that both judge a pair alike.

**A gap a third object lies across is not touching**, however thin the third: a cube on a container's 1 mm
floor is near the table only through the floor, a cube against a box's inner wall is near what stands
outside only through the wall. *Across* means that the straight gap between the two objects' closest
points is blocked (:func:`secrun.sim.solids.blocked`): at some point of it, checked every 0.25 mm, the
other objects' solid holds the point and the four points 0.25 mm from it across the gap, and nothing but
solid lies that far along the gap (that solid, or one of the two objects). A floor or wall 1 mm thick does
that at its middle, wherever the gap crosses it (a tilted cube's edge 2 mm above the floor, a cube against
the wall over the floor's edge, a cube sunk into the floor to a hair above the table); the table a hair
under the bottom edges of two boxes side by side does not: just above the gap there is air, or a box.

**A contact through a third object is not touching either**, nor a gap opened past one. At 1 ms steps an
object landing at 1.4 m/s (a 10 cm drop) moves 1.4 mm between two collision checks: for a few milliseconds
it can overlap a 1 mm floor completely and poke into the table under it (or hang below a cover's top, over
what the cover stands over), until the floor pushes it back up. Such a contact lies *through* the floor:
from the table's surface into the object, along the contact normal and within the contact margin, a
blocked point of the floor lies 0.25 mm deep in the object. A real contact has none: past its surface lies
the object itself, overlapped that deep by nothing else (a floor on the table sinks into it 0.01 mm). A gap
is looked at the same way past its two ends, into each object.

What can lie between: every other object (a run's other roles and the table, a task's other objects);
across a gap, touching the two or not; through a contact or past a gap's end, one overlapping either by
more than 0.25 mm (as a floor overlaps what passed into it). Limits: only the closest points of each pair
of geoms are looked at, so a gap elsewhere between the same two geoms goes unseen; a solid thinner than
0.5 mm is not seen between, and one that two objects side by side sink into by more than 0.25 mm is taken
to lie between them (resting contacts sink 0.01 mm; a 20 kg ball on a light box's 1 mm floor 0.3 mm).
Cost: world boxes rule out most geom pairs and fillers (the two objects' own first, the others' only for a
gap within the margin); ``mj_geomDistance`` runs only for geom pairs whose boxes come within the margin;
contacts are looked through (and a gap's ends past) only while a third object overlaps one of the two by
more than 0.25 mm, which the contacts' depths tell before any box is computed.
"""

from __future__ import annotations

from collections.abc import Mapping

import mujoco
import numpy as np

from secrun.sim.objects import geom_boxes
from secrun.sim.solids import GAP_INSIDE, Boxes, Fillers, blocked, into


def near_with_nothing_between(
    model: mujoco.MjModel,
    data: mujoco.MjData,
    geoms: tuple[np.ndarray, np.ndarray],
    boxes: tuple[Boxes, Boxes],
    fillers: Fillers,
    margin: float,
    fromto: np.ndarray,
    past_ends: bool = True,
) -> bool:
    """Some geom of the first object comes closer than ``margin`` to one of the second, and the
    ``fillers`` (the other objects' geoms) do not lie across that gap (:func:`secrun.sim.solids.blocked`),
    nor, with ``past_ends``, past its ends inside either object.

    Args:
        model, data: the simulation.
        geoms: the two objects' colliding geom ids.
        boxes: the world boxes of those geoms, this tick (:func:`secrun.sim.objects.geom_boxes`).
        fillers: the geoms that could lie between, with their world boxes this tick.
        margin: the contact margin [m].
        fromto: six floats ``mj_geomDistance`` writes the closest points into (kept to spare allocations).
        past_ends: look past the gap's ends too (False when no filler overlaps either object deeply).
    """
    (ga, gb), ((lo_a, hi_a), (lo_b, hi_b)) = geoms, boxes
    gap = np.maximum(lo_b[None] - hi_a[:, None], lo_a[:, None] - hi_b[None]).max(2)
    for i, j in zip(*np.nonzero(gap < margin), strict=True):
        if mujoco.mj_geomDistance(model, data, int(ga[i]), int(gb[j]), margin, fromto) >= margin:
            continue
        pair = (np.concatenate((ga, gb)), np.concatenate((lo_a, lo_b)), np.concatenate((hi_a, hi_b)))
        near, far = fromto[:3].copy(), fromto[3:].copy()
        if blocked(model, data, fillers, pair, near, far):
            continue
        # Or the gap opened past a third object an object went through (a cube through a cover's top).
        across = far - near
        length = float(np.linalg.norm(across))
        if (
            past_ends
            and length > 1e-9
            and any(
                blocked(
                    model, data, fillers, pair, *into(data, int(geom), surface, way * across / length, margin)
                )
                for geom, surface, way in ((ga[i], near, -1.0), (gb[j], far, 1.0))
            )
        ):
            continue
        return True
    return False


def touching_through(
    model: mujoco.MjModel,
    data: mujoco.MjData,
    contacts: np.ndarray,
    into_boxes: Boxes,
    pair: Fillers,
    fillers: Fillers,
    margin: float,
) -> bool:
    """Every one of ``contacts`` (indices into ``data.contact``, between two objects) lies through the
    ``fillers``: from one object's surface into the other, along the contact normal and within ``margin``,
    a blocked point of their solid lies :data:`~secrun.sim.solids.GAP_INSIDE` deep in that object.
    False without contacts.

    Args:
        model, data: the simulation (its contacts as the last ``mj_step`` found them).
        contacts: the contacts between the two objects.
        into_boxes: the world boxes of each contact's geom2 then geom1 (two rows per contact), this tick.
        pair: the two objects' geoms, with their world boxes this tick.
        fillers: the geoms that could lie between, with their world boxes this tick.
        margin: the contact margin [m]: how far into the object to look.
    """
    if not contacts.size:
        return False
    contact = data.contact
    # Cheap first: a filler can lie through a contact only where its box reaches GAP_INSIDE deep into the
    # box of the geom gone into (geom2, then geom1, of each contact); each contact needs one.
    into_geoms = np.stack((contact.geom2[contacts], contact.geom1[contacts]), axis=1)
    lo_in, hi_in = into_boxes
    _, lo, hi = fillers
    deep = (lo[None] <= hi_in[:, None] - GAP_INSIDE) & (lo_in[:, None] + GAP_INSIDE <= hi[None])
    ways = deep.all(2).any(1).reshape(into_geoms.shape)
    if not ways.any(1).all():
        return False
    for k, geoms, way in zip(contacts, into_geoms, ways, strict=True):
        # The normal points from geom1 to geom2; pos lies halfway between the overlapping surfaces, geom1's
        # reaching |dist|/2 past it along the normal, geom2's as far back.
        normal, pos, half = contact.frame[k, :3], contact.pos[k], abs(float(contact.dist[k])) / 2
        if not any(
            blocked(
                model,
                data,
                fillers,
                pair,
                *into(data, int(geom), pos + side * half * normal, side * normal, margin),
            )
            for geom, side, open_ in zip(geoms, (1.0, -1.0), way, strict=True)
            if open_
        ):
            return False
    return True


class Between:
    """The two tests of this module for one set of objects (a run's roles, a task's objects), sharing their
    geoms' world boxes within one read.

    Args:
        model: the simulation's model.
        members: per object (an index), its colliding geom ids; objects without geoms are left out.
        margin: the contact margin [m].
        also: geoms of no member that lie between any two members all the same (the table, when no role
            is bound to it).
    """

    def __init__(
        self,
        model: mujoco.MjModel,
        members: Mapping[int, np.ndarray],
        margin: float,
        also: np.ndarray | None = None,
    ) -> None:
        self.model, self.margin = model, margin
        self._members = {i: np.asarray(g, dtype=np.int64) for i, g in members.items()}
        also = np.zeros(0, np.int64) if also is None else np.asarray(also, dtype=np.int64)
        self._all = np.concatenate([*self._members.values(), also])
        starts = np.cumsum([0] + [len(g) for g in self._members.values()])
        self._rows = {i: np.arange(starts[k], starts[k + 1]) for k, i in enumerate(self._members)}
        extra = np.arange(starts[-1], starts[-1] + len(also))
        # Per pair: the others, and their geoms' rows among all the geoms (the extra geoms' too).
        self._others = {
            (i, j): [c for c in self._members if c not in (i, j)] for i in members for j in members
        }
        self._other_rows = {
            pair: np.concatenate([np.zeros(0, np.int64), *(self._rows[c] for c in others), extra])
            for pair, others in self._others.items()
        }
        self._pair_rows = {
            (i, j): np.concatenate((self._rows[i], self._rows[j]))
            for i in self._members
            for j in self._members
        }
        self._owner = np.full(model.ngeom, -1, dtype=np.int64)  # geom -> member
        for i, g in self._members.items():
            self._owner[g] = i
        self._row_of = np.zeros(model.ngeom, dtype=np.int64)  # geom -> its row in the boxes
        self._row_of[self._all] = np.arange(len(self._all))
        self._deep: set[tuple[int, int]] = set()
        self._read: tuple[int, float] | None = None  # the read and sim time of the boxes
        self._deep_read: tuple[int, float] | None = None  # ... and of ``_deep``
        self._member_read: tuple[int, float] | None = None  # ... and of ``_member_box``
        self._member_box: dict[int, Boxes] = {}
        self._lo = self._hi = np.zeros((0, 3))
        self._fromto = np.zeros(6)

    def near(self, data: mujoco.MjData, a: int, b: int, read: int) -> bool:
        """Objects ``a`` and ``b`` (not in contact) are closer than the margin, and no other object of the
        set lies across the gap (:func:`near_with_nothing_between`). ``read``: the caller's count of reads,
        with ``data.time`` the key of the boxes kept."""
        # Cheap first: most pairs the bounds test lets through are still farther apart than the margin
        # geom box by geom box, which the two objects' own boxes tell without everyone else's.
        (lo_a, hi_a), (lo_b, hi_b) = self._member_boxes(data, read, a), self._member_boxes(data, read, b)
        gap = np.maximum(lo_b[None] - hi_a[:, None], lo_a[:, None] - hi_b[None]).max(2)
        if not (gap < self.margin).any():
            return False
        lo, hi = self.boxes(data, read)
        self._overlaps(data, read)
        ia, ib, rows = self._rows[a], self._rows[b], self._other_rows[a, b]
        return near_with_nothing_between(
            self.model,
            data,
            (self._members[a], self._members[b]),
            ((lo[ia], hi[ia]), (lo[ib], hi[ib])),
            (self._all[rows], lo[rows], hi[rows]),
            self.margin,
            self._fromto,
            past_ends=self._overlapped(a, b),
        )

    def _overlapped(self, a: int, b: int) -> bool:
        """Another object overlaps ``a`` or ``b`` by more than GAP_INSIDE somewhere now (this read's)."""
        deep = self._deep
        return bool(deep) and any((a, c) in deep or (b, c) in deep for c in self._others[a, b])

    def through(self, data: mujoco.MjData, a: int, b: int, read: int) -> bool:
        """Objects ``a`` and ``b``, in contact, touch only through another object of the set
        (:func:`touching_through`); looked for only while another object overlaps one of them deeply."""
        # Cheap first: a third object lies through a contact only where it overlaps one of the two deeply,
        # which the contacts' depths tell; the geoms' boxes only then (most ticks, no overlap is that deep).
        self._overlaps(data, read)
        if not self._overlapped(a, b):
            return False
        lo, hi = self.boxes(data, read)
        owner, found = self._owner, slice(0, data.ncon)
        first, second = owner[data.contact.geom1[found]], owner[data.contact.geom2[found]]
        contacts = np.flatnonzero(((first == a) & (second == b)) | ((first == b) & (second == a)))
        row = self._row_of[np.stack((data.contact.geom2[contacts], data.contact.geom1[contacts]), 1).ravel()]
        rows, pair = self._other_rows[a, b], self._pair_rows[a, b]
        return touching_through(
            self.model,
            data,
            contacts,
            (lo[row], hi[row]),
            (self._all[pair], lo[pair], hi[pair]),
            (self._all[rows], lo[rows], hi[rows]),
            self.margin,
        )

    def boxes(self, data: mujoco.MjData, read: int) -> Boxes:
        """Every member geom's world box (rows: the members' geoms in order, :meth:`rows`), computed once
        per ``read`` in one pass, afresh when the world stepped in between."""
        key = (read, data.time)
        if self._read != key:
            self._lo, self._hi = geom_boxes(self.model, data, self._all)
            self._read = key
        return self._lo, self._hi

    def _member_boxes(self, data: mujoco.MjData, read: int, member: int) -> Boxes:
        """The world boxes of one member's geoms, once per ``read`` (and sim time): the rows of
        :meth:`boxes` (computed row by row alike), or those rows themselves when it has been computed."""
        key = (read, data.time)
        if self._read == key:
            rows = self._rows[member]
            return self._lo[rows], self._hi[rows]
        if self._member_read != key:
            self._member_read = key
            self._member_box = {}
        box = self._member_box.get(member)
        if box is None:
            box = self._member_box[member] = geom_boxes(self.model, data, self._members[member])
        return box

    def _overlaps(self, data: mujoco.MjData, read: int) -> None:
        """Finds, once per ``read`` (and sim time), the pairs of members that overlap by more than
        GAP_INSIDE somewhere (a hard landing's), into ``_deep``; kept apart from :meth:`boxes` because a
        contact that is not through anything needs only this."""
        key = (read, data.time)
        if self._deep_read == key:
            return
        self._deep_read = key
        contact = data.contact
        dist = contact.dist
        # Resting contacts sink about 0.01 mm: almost every read, no contact is that deep, one test says so.
        if not dist.size or dist.min() >= -GAP_INSIDE:
            self._deep = set()
            return
        deep = np.flatnonzero(dist < -GAP_INSIDE)
        first = self._owner[contact.geom1[deep]]
        second = self._owner[contact.geom2[deep]]
        self._deep = {(int(i), int(j)) for i, j in zip(first, second, strict=True)}
        self._deep |= {(j, i) for i, j in self._deep}

    def rows(self, member: int) -> np.ndarray:
        """The rows of ``member``'s geoms in :meth:`boxes`."""
        return self._rows[member]


__all__ = ("Between", "near_with_nothing_between", "touching_through")
