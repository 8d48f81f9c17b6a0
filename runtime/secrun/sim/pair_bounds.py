"""Which role pairs are surely farther apart than the contact margin: one vectorised test of bounding
spheres (and a static place's own box) for all six pairs, before the exact nearness test of
:mod:`secrun.sim.nearness` on the pairs it cannot rule out.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import mujoco
import numpy as np

from secrun.sim.objects import SceneObject, geom_boxes
from secrun.spec import PAIRS, Role

__all__ = ("PairBounds",)

_INDEX = {role: i for i, role in enumerate((Role.TOOL, Role.OBJ1, Role.OBJ2, Role.PLACE))}
#: Each row's two roles, as indices into the tool, obj1, obj2, place order.
_PAIRS = np.array([(_INDEX[a], _INDEX[b]) for a, b in PAIRS])


class PairBounds:
    """Per role pair R1..R6, whether the two are surely farther apart than the margin: one vectorised test
    for all six pairs, so that only the pairs it cannot rule out go to :func:`near_with_nothing_between`.

    Each role's bound is a sphere fixed in its body frame that holds all its colliding geoms (the hand's
    centred among its geoms, not at the flange, and grown by ``opening``); a static box place (the table) is
    far better bounded by its own world box than by a sphere.

    Attributes:
        margin: the contact margin [m] the test is for.
    """

    def __init__(
        self,
        model: mujoco.MjModel,
        data: mujoco.MjData,
        objects: Sequence[SceneObject | None],
        members: Mapping[int, np.ndarray],
        opening: float = 0.0,
        margin: float = 0.0,
    ) -> None:
        """Measures the bounds at the current state.

        Args:
            model, data: the simulation. objects: per role, its object or None. members: per role with
                geoms, its colliding geom ids. opening: what the hand's bound (role 0) grows by [m].
            margin: the contact margin [m].
        """
        self.margin = margin
        self._body = np.array([o.body if o is not None else 0 for o in objects])
        self._radius = np.zeros(4)
        self._centre_local = np.zeros((4, 3))
        for i, geoms in members.items():
            body_pos, body_rot = data.xpos[self._body[i]], data.xmat[self._body[i]].reshape(3, 3)
            local = (data.geom_xpos[geoms] - body_pos) @ body_rot
            rbound = model.geom_rbound[geoms]
            centre = ((local - rbound[:, None]).min(0) + (local + rbound[:, None]).max(0)) / 2
            self._centre_local[i] = centre
            grown = opening if i == 0 else 0.0
            self._radius[i] = float((np.linalg.norm(local - centre, axis=1) + rbound).max()) + grown
        self._pair_a, self._pair_b = _PAIRS[:, 0].copy(), _PAIRS[:, 1].copy()
        place = objects[3]
        self._place_box = None
        if place is not None and place.geoms and model.body_dofnum[place.body] == 0 and place.shape == "box":
            lo, hi = geom_boxes(model, data, members[3])
            self._place_box = (lo.min(0), hi.max(0))
        self._place_rows = np.flatnonzero(self._pair_b == 3)
        self._place_other = self._pair_a[self._place_rows]
        # Reach without the margin: the radii of the pair (the place's box: only the other's radius).
        self._reach = self._radius[self._pair_a] + self._radius[self._pair_b]
        if self._place_box is not None:
            self._reach[self._place_rows] = self._radius[self._place_other]
        # The same test in Python scalars for :meth:`far_rows`: per role with geoms its body and the bound's
        # centre in the body frame (None when it is the body's origin, as for most objects: no rotation to
        # apply); per pair row its roles, whether the place's box stands in for the place, and the squared
        # reach with the margin.
        self._bounded = [
            (i, int(self._body[i]), self._centre_local[i].tolist() if self._centre_local[i].any() else None)
            for i in members
        ]
        reach2 = ((self._reach + margin) ** 2).tolist()
        self._rows = [
            (int(a), int(b), self._place_box is not None and b == 3, r)
            for a, b, r in zip(self._pair_a, self._pair_b, reach2, strict=True)
        ]
        self._box = tuple(v.tolist() for v in self._place_box) if self._place_box is not None else None

    def far_rows(self, data: mujoco.MjData) -> list[bool]:
        """Per pair row: surely farther apart than the margin (:meth:`far`'s test, in Python floats: on six
        pairs of four bodies that is a third of the numpy version's cost). A row with a role without geoms
        reads True (no nearness to judge)."""
        xpos, xmat = data.xpos, data.xmat
        centre: list[tuple[float, float, float] | None] = [None] * 4
        for i, body, local in self._bounded:
            x, y, z = xpos[body].tolist()
            if local is not None:
                m = xmat[body].tolist()
                u, v, w = local
                x += m[0] * u + m[1] * v + m[2] * w
                y += m[3] * u + m[4] * v + m[5] * w
                z += m[6] * u + m[7] * v + m[8] * w
            centre[i] = (x, y, z)
        out = []
        for a, b, boxed, reach2 in self._rows:
            ca = centre[a]
            if ca is None:
                out.append(True)
                continue
            if boxed:
                assert self._box is not None
                (lx, ly, lz), (hx, hy, hz) = self._box
                dx = max(lx - ca[0], ca[0] - hx, 0.0)
                dy = max(ly - ca[1], ca[1] - hy, 0.0)
                dz = max(lz - ca[2], ca[2] - hz, 0.0)
            else:
                cb = centre[b]
                if cb is None:
                    out.append(True)
                    continue
                dx, dy, dz = ca[0] - cb[0], ca[1] - cb[1], ca[2] - cb[2]
            out.append(dx * dx + dy * dy + dz * dz >= reach2)
        return out

    def far(self, data: mujoco.MjData) -> np.ndarray:
        """Per pair row: surely farther apart than the margin."""
        # Squared distances against squared reach (radii + margin): no square roots, few numpy calls (each
        # costs about a microsecond on arrays this small, whatever it computes).
        body = self._body
        turned = data.xmat[body].reshape(-1, 3, 3) @ self._centre_local[:, :, None]
        centre = data.xpos[body] + turned[:, :, 0]
        apart = centre[self._pair_a] - centre[self._pair_b]
        distance2 = (apart * apart).sum(1)
        if self._place_box is not None:
            lo, hi = self._place_box
            outside = np.maximum(np.maximum(lo - centre, centre - hi), 0.0)
            distance2[self._place_rows] = (outside * outside).sum(1)[self._place_other]
        return distance2 >= (self._reach + self.margin) ** 2
