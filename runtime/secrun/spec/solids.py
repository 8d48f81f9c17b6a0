"""The solid pieces of a scene, and how deep a point lies inside them: geometry without physics.

Each object is built from the pieces the scene builder gives it (runtime/secrun/sim/bodies.py): a box, an
upright cylinder or a ball is one solid; a container is a floor and a round wall, a cover a round wall and
a top, an open box a floor and four walls. Content (a liquid) is not solid: nothing collides with it. The
table top is solid everywhere below its surface.

How deep a point lies is how far it must go to be in no solid at all, straight up or sideways out of the
piece it is in (never down: what is below a piece holds it up). Pieces that touch count as one: a point
in a container's floor is as deep as the floor's top above it, not as the floor's underside below it, and
a point below the table top under a container as deep as that floor's top.

Frames: world [m]; ``yaw`` turns a piece about world z [rad].
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Literal

import numpy as np

from secrun.spec.layout import TABLE_TOP_Z
from secrun.spec.scene import ObjectShape, ObjectSpec

#: A point this close to a surface [m] lies on it: a position meant to touch a surface lies at depth 0,
#: and the softness of contacts sinks resting objects by tenths of a millimetre.
TOLERANCE = 0.001
#: The flat segments a round wall is built of (sim/bodies.py): its inside is a polygon, wider at the
#: corners than its inscribed circle, so only what lies outside that polygon everywhere counts as wall.
WALL_SEGMENTS = 12

#: The forms of a piece: an oriented box, an upright cylinder, an upright ring (a round wall), a ball, and
#: everything below a height (the table).
Form = Literal["box", "cylinder", "ring", "ball", "below"]
#: What a piece is of its object (a message names it: "the floor of bowl").
PieceName = Literal["", "floor", "wall", "top"]


@dataclass(frozen=True)
class Piece:
    """One solid piece of an object.

    Attributes:
        owner: the name of the object it belongs to (``table`` for the table top).
        name: which piece of it ("" for a solid object, else floor, wall or top).
        form: its form (:data:`Form`).
        centre: its centre, world [m] (``below``: a point on the plane).
        size: box: half extents x, y, z; cylinder: radius, -, half height; ring: outer radius, inner
            radius, half height; ball: radius [m].
        yaw: a box's turn about world z [rad].
    """

    owner: str
    name: PieceName
    form: Form
    centre: tuple[float, float, float]
    size: tuple[float, float, float] = (0.0, 0.0, 0.0)
    yaw: float = 0.0

    def spans(self, point: np.ndarray, direction: np.ndarray) -> list[tuple[float, float]]:
        """The stretches ``[t0, t1]`` of the ray ``point + t direction`` that lie inside this piece."""
        c = np.asarray(self.centre)
        if self.form == "below":
            if direction[2] > 0:
                return [(-np.inf, (c[2] - point[2]) / direction[2])]
            return [(-np.inf, np.inf)] if point[2] < c[2] else []
        p, d = point - c, direction
        if self.form == "box":
            cos, sin = np.cos(self.yaw), np.sin(self.yaw)
            turn = np.array([[cos, sin, 0.0], [-sin, cos, 0.0], [0.0, 0.0, 1.0]])
            return _slabs(turn @ p, turn @ d, np.asarray(self.size))
        if self.form == "ball":
            return _quadratic(p, d, self.size[0])
        height = _slabs(p[2:], d[2:], np.asarray(self.size[2:]))
        outer = _quadratic(np.append(p[:2], 0.0), np.append(d[:2], 0.0), self.size[0])
        spans = _intersect(outer, height)
        if self.form == "ring":
            inner = _quadratic(np.append(p[:2], 0.0), np.append(d[:2], 0.0), self.size[1])
            spans = _subtract(spans, inner)
        return spans

    def contains(self, point: np.ndarray) -> bool:
        """``point`` lies in this piece or on its surface (plain arithmetic: it is asked of every point)."""
        x, y, z = (float(v) - c for v, c in zip(point, self.centre, strict=True))
        if self.form == "below":
            return z <= 0.0
        if self.form == "ball":
            return x * x + y * y + z * z <= self.size[0] ** 2
        if abs(z) > self.size[2]:
            return False
        if self.form == "box":
            cos, sin = math.cos(self.yaw), math.sin(self.yaw)
            return abs(cos * x + sin * y) <= self.size[0] and abs(-sin * x + cos * y) <= self.size[1]
        r2 = x * x + y * y
        return r2 <= self.size[0] ** 2 and (self.form == "cylinder" or r2 >= self.size[1] ** 2)

    def contains_any(self, points: np.ndarray, below_top: float = 0.0) -> np.ndarray:
        """Which of ``points`` (rows) lie in this piece or on its surface, at least ``below_top`` [m] under
        its top: :meth:`contains` of many."""
        d = points - np.asarray(self.centre)
        if self.form == "below":
            return d[:, 2] <= -below_top
        if self.form == "ball":
            return (d**2).sum(axis=1) <= self.size[0] ** 2
        within = (d[:, 2] >= -self.size[2]) & (d[:, 2] <= self.size[2] - below_top)
        if self.form == "box":
            cos, sin = math.cos(self.yaw), math.sin(self.yaw)
            u, v = cos * d[:, 0] + sin * d[:, 1], -sin * d[:, 0] + cos * d[:, 1]
            return within & (np.abs(u) <= self.size[0]) & (np.abs(v) <= self.size[1])
        r2 = d[:, 0] ** 2 + d[:, 1] ** 2
        within &= r2 <= self.size[0] ** 2
        return within if self.form == "cylinder" else within & (r2 >= self.size[1] ** 2)

    def covers(self, xy: np.ndarray, margin: float) -> bool:
        """The vertical line through ``xy`` runs through this piece at least ``margin`` [m] inside its
        sides."""
        c = np.asarray(self.centre)
        if self.form == "below":
            return True
        if self.form == "box":
            cos, sin = np.cos(self.yaw), np.sin(self.yaw)
            d = xy - c[:2]
            local = np.array([cos * d[0] + sin * d[1], -sin * d[0] + cos * d[1]])
            return bool((np.abs(local) <= np.asarray(self.size[:2]) - margin).all())
        r = float(np.hypot(*(xy - c[:2])))
        if self.form == "ring":
            return self.size[1] + margin <= r <= self.size[0] - margin
        return r <= self.size[0] - margin

    def outward(self, point: np.ndarray) -> list[np.ndarray]:
        """The horizontal directions out of this piece from ``point``: a box's faces, a round piece's
        radius (a ring's both ways); the table has none."""
        if self.form == "below":
            return []
        if self.form == "box":
            cos, sin = np.cos(self.yaw), np.sin(self.yaw)
            x, y = np.array([cos, sin, 0.0]), np.array([-sin, cos, 0.0])
            return [x, -x, y, -y]
        radial = np.append(point[:2] - np.asarray(self.centre[:2]), 0.0)
        norm = float(np.linalg.norm(radial))
        radial = radial / norm if norm > 1e-9 else np.array([1.0, 0.0, 0.0])
        return [radial, -radial] if self.form == "ring" else [radial]


@dataclass(frozen=True)
class Depth:
    """How deep a point lies in the solids.

    Attributes:
        piece: the piece it lies in (an object's rather than the table's). top: the piece whose top the way
            straight up crosses last (under a container's floor, in the table: the floor). up: how far the
            point must rise to be in no solid [m]. side: how far it must go sideways out of ``piece`` to be
            in no solid (inf: no way out sideways) [m].
    """

    piece: Piece
    top: Piece
    up: float
    side: float

    @property
    def depth(self) -> float:
        """The shortest way out [m]."""
        return min(self.up, self.side)


def depth_in(point: np.ndarray, pieces: list[Piece]) -> Depth | None:
    """How deep ``point`` lies in ``pieces``: None when it is in none of them deeper than
    :data:`TOLERANCE`.

    In an object's pieces, the shortest way out up or sideways through them counts (the table is left out:
    a point touching a box's side below the table top is in the table, not in the box). Below the table
    top, the way straight up counts, through the objects standing right over the point (under a container,
    up through its floor).
    """
    objects = [p for p in pieces if p.form != "below"]
    inside = [p for p in objects if p.contains(point)]
    best: Depth | None = None
    for piece in inside:
        up, top = _way_out(point, _UP, objects)
        side = min((_way_out(point, d, objects)[0] for d in piece.outward(point)), default=np.inf)
        found = Depth(piece, top or piece, up, side)
        if found.depth > TOLERANCE and (best is None or found.depth > best.depth):
            best = found
    if best is not None:
        return best
    table = next((p for p in pieces if p.form == "below"), None)
    if table is None or point[2] >= table.centre[2] - TOLERANCE:
        return None
    over = [table, *(p for p in objects if p.covers(point[:2], TOLERANCE))]
    up, top = _way_out(point, _UP, over)
    return Depth(table, top or table, up, np.inf)


def deepest(points: np.ndarray, pieces: list[Piece]) -> list[tuple[np.ndarray, Depth]]:
    """:func:`depth_in` of each of ``points`` (rows) that lies in a piece deeper than :data:`TOLERANCE`,
    with the point; the others are sorted out at once (a point deeper than that in a piece is lower than
    its top by more, since the way out straight up would do)."""
    # A point on a top (set down on a floor, a tool on a top) is in no piece deeper than TOLERANCE.
    low = np.zeros(len(points), dtype=bool)
    for piece in pieces:
        low |= piece.contains_any(points, below_top=TOLERANCE)
    out = []
    for point in points[low]:
        found = depth_in(point, pieces)
        if found is not None:
            out.append((point, found))
    return out


def table_piece() -> Piece:
    """The table top: solid everywhere below its surface."""
    return Piece("table", "", "below", (0.0, 0.0, TABLE_TOP_Z))


def pieces_of(
    obj: ObjectSpec, size: tuple[float, ...], x: float, y: float, yaw: float, bottom: float
) -> list[Piece]:
    """The solid pieces of an object standing upright with its bottom at ``bottom`` [m], its centre over
    ``(x, y)``, turned by ``yaw`` [rad]; none for content, the hand and the table (:func:`table_piece`)."""
    shape, name = obj.shape, obj.name
    if shape in (ObjectShape.CONTENT, ObjectShape.HAND, ObjectShape.TABLE):
        return []
    if shape in (ObjectShape.BOX, ObjectShape.OPEN_BOX):
        hx, hy, hz = (v / 2 for v in size)
        if shape is ObjectShape.BOX:
            return [Piece(name, "", "box", (x, y, bottom + hz), (hx, hy, hz), yaw)]
        wall, floor = obj.wall, obj.floor_thickness
        cos, sin = np.cos(yaw), np.sin(yaw)
        out = [
            Piece(name, "floor", "box", (x, y, bottom + floor / 2), (hx - wall, hy - wall, floor / 2), yaw)
        ]
        for local, half in (
            ((hx - wall / 2, 0.0), (wall / 2, hy, hz)),
            ((-hx + wall / 2, 0.0), (wall / 2, hy, hz)),
            ((0.0, hy - wall / 2), (hx - wall, wall / 2, hz)),
            ((0.0, -hy + wall / 2), (hx - wall, wall / 2, hz)),
        ):
            cx, cy = x + cos * local[0] - sin * local[1], y + sin * local[0] + cos * local[1]
            out.append(Piece(name, "wall", "box", (cx, cy, bottom + hz), half, yaw))
        return out
    if shape is ObjectShape.SPHERE:
        r = size[0] / 2
        return [Piece(name, "", "ball", (x, y, bottom + r), (r, r, r))]
    radius, hz = size[0] / 2, size[1] / 2
    if shape is ObjectShape.CYLINDER:
        return [Piece(name, "", "cylinder", (x, y, bottom + hz), (radius, radius, hz))]
    inner = (radius - obj.wall) / np.cos(np.pi / WALL_SEGMENTS)
    ring = Piece(name, "wall", "ring", (x, y, bottom + hz), (radius, inner, hz))
    cap = obj.wall if shape is ObjectShape.COVER else obj.floor_thickness
    cap_z = bottom + size[1] - cap / 2 if shape is ObjectShape.COVER else bottom + cap / 2
    disc = Piece(
        name,
        "top" if shape is ObjectShape.COVER else "floor",
        "cylinder",
        (x, y, cap_z),
        (radius - obj.wall, radius - obj.wall, cap / 2),
    )
    return [disc, ring]


#: Spacing of the points sampled round a lower face's outline, and over its inside [m]: a 4 mm wall the
#: outline crosses is met by a point at least 1 mm inside it; an object under the face's inside, by the grid.
OUTLINE_STEP, INSIDE_STEP = 0.002, 0.002


def hull_of(obj: ObjectSpec, size: tuple[float, ...], x: float, y: float, yaw: float, bottom: float) -> Piece:
    """The solid an object would be if it were not hollow: its bounding box or upright cylinder."""
    if obj.shape in (ObjectShape.BOX, ObjectShape.OPEN_BOX):
        hx, hy, hz = (v / 2 for v in size)
        return Piece(obj.name, "", "box", (x, y, bottom + hz), (hx, hy, hz), yaw)
    radius = size[0] / 2
    height = size[0] if obj.shape is ObjectShape.SPHERE else size[1]
    return Piece(obj.name, "", "cylinder", (x, y, bottom + height / 2), (radius, radius, height / 2))


def underside_points(
    obj: ObjectSpec, size: tuple[float, ...], x: float, y: float, yaw: float, bottom: float
) -> np.ndarray:
    """World points on the faces of an object that look down [m], one row each, the object standing with
    its underside's centre at ``(x, y, bottom)``: its lower face (outline and inside; a ball touches at one
    point, a cover stands on its rim) and a cover's ceiling, the underside of its top."""
    if obj.shape is ObjectShape.SPHERE:
        return np.array([[x, y, bottom]])
    if obj.shape in (ObjectShape.BOX, ObjectShape.OPEN_BOX):
        hx, hy = size[0] / 2, size[1] / 2
        nx, ny = (max(2, math.ceil(2 * h / OUTLINE_STEP) + 1) for h in (hx, hy))
        xs, ys = np.linspace(-hx, hx, nx), np.linspace(-hy, hy, ny)
        outline = np.vstack(
            [np.column_stack((xs, np.full(nx, s * hy))) for s in (-1, 1)]
            + [np.column_stack((np.full(ny, s * hx), ys)) for s in (-1, 1)]
        )
        gx = np.linspace(-hx, hx, max(2, math.ceil(2 * hx / INSIDE_STEP) + 1))
        gy = np.linspace(-hy, hy, max(2, math.ceil(2 * hy / INSIDE_STEP) + 1))
        local = np.vstack((outline, np.array(np.meshgrid(gx, gy)).reshape(2, -1).T))
        cos, sin = math.cos(yaw), math.sin(yaw)
        xy = local @ np.array([[cos, sin], [-sin, cos]]) + [x, y]
        return np.column_stack((xy, np.full(len(xy), bottom)))
    radius = size[0] / 2
    if obj.shape is ObjectShape.COVER:
        rim = _disc(x, y, bottom, radius, radius - obj.wall)
        return np.vstack((rim, _disc(x, y, bottom + size[1] - obj.wall, radius - obj.wall, 0.0)))
    return _disc(x, y, bottom, radius, 0.0)


def _disc(x: float, y: float, z: float, outer: float, inner: float) -> np.ndarray:
    """Points on a horizontal ring from ``inner`` to ``outer`` radius [m] (a disc for ``inner`` 0): its
    outer circle closely, its inside on rings :data:`INSIDE_STEP` apart, the centre of a disc."""
    rings = [(outer, OUTLINE_STEP)]
    steps = max(1, math.ceil((outer - inner) / INSIDE_STEP))
    rings += [(outer - (outer - inner) * k / steps, INSIDE_STEP) for k in range(1, steps + 1)]
    points = [[x, y, z]] if inner == 0.0 else []
    for radius, step in rings:
        if radius <= 0.0:
            continue
        n = max(8, math.ceil(2 * math.pi * radius / step))
        angle = np.linspace(0.0, 2 * np.pi, n, endpoint=False)
        points += np.column_stack(
            (x + radius * np.cos(angle), y + radius * np.sin(angle), np.full(n, z))
        ).tolist()
    return np.array(points)


_UP = np.array([0.0, 0.0, 1.0])


def _way_out(point: np.ndarray, direction: np.ndarray, pieces: list[Piece]) -> tuple[float, Piece | None]:
    """How far along ``direction`` from ``point`` the first place in no piece lies [m] (inf: none), and the
    piece whose surface is crossed there."""
    spans = sorted(
        ((t0, t1, p) for p in pieces for t0, t1 in p.spans(point, direction) if t1 >= 0.0),
        key=lambda s: (s[0], s[1]),
    )
    t, last = 0.0, None
    moved = True
    while moved:
        moved = False
        for t0, t1, piece in spans:
            if t0 <= t + 1e-9 and t1 > t:
                t, last, moved = t1, piece, True
    return t, last


def _slabs(p: np.ndarray, d: np.ndarray, half: np.ndarray) -> list[tuple[float, float]]:
    """Where the ray lies within ``|p + t d| <= half`` on every axis."""
    lo, hi = -np.inf, np.inf
    for pi, di, hi_ in zip(p, d, half, strict=True):
        if abs(di) < 1e-12:
            if abs(pi) > hi_:
                return []
            continue
        a, b = sorted(((-hi_ - pi) / di, (hi_ - pi) / di))
        lo, hi = max(lo, a), min(hi, b)
    return [(lo, hi)] if lo <= hi else []


def _quadratic(p: np.ndarray, d: np.ndarray, radius: float) -> list[tuple[float, float]]:
    """Where the ray lies within ``radius`` of the origin (``d`` may be zero: the point alone)."""
    a, b, c = float(d @ d), float(2 * p @ d), float(p @ p) - radius**2
    if a < 1e-12:
        return [(-np.inf, np.inf)] if c <= 0 else []
    disc = b * b - 4 * a * c
    if disc < 0:
        return []
    root = np.sqrt(disc)
    return [((-b - root) / (2 * a), (-b + root) / (2 * a))]


def _intersect(a: list[tuple[float, float]], b: list[tuple[float, float]]) -> list[tuple[float, float]]:
    out = [(max(a0, b0), min(a1, b1)) for a0, a1 in a for b0, b1 in b]
    return [(lo, hi) for lo, hi in out if lo <= hi]


def _subtract(a: list[tuple[float, float]], b: list[tuple[float, float]]) -> list[tuple[float, float]]:
    out = list(a)
    for b0, b1 in b:
        out = [s for lo, hi in out for s in ((lo, min(hi, b0)), (max(lo, b1), hi)) if s[0] < s[1]]
    return out


__all__ = (
    "INSIDE_STEP",
    "OUTLINE_STEP",
    "TOLERANCE",
    "WALL_SEGMENTS",
    "Depth",
    "Piece",
    "deepest",
    "depth_in",
    "hull_of",
    "pieces_of",
    "table_piece",
    "underside_points",
)
