"""Where a move counts as having got there: the tolerances that success is judged with.

Success means the world got there, so a placement is judged by the object placed, not by the hand: a
cup that slid 3 cm down in the pads and lands on the bucket while the hand is still 3 cm above its
target has arrived; a cup that touches the table 22 cm short of the goal has not.

- **A placement** (a contact the chain expects, made by the object a move carries) counts where that
  object lies within :func:`placement_tolerance` of where the move was putting it, horizontally: a
  put-down's last leg goes down, so how high along it the contact is made says nothing (a cup that slid
  in the pads touches sooner), while how far it is across is where it was put. A push that should bring
  an object to the goal counts with the object that close to the goal.
- **An arrival**: a move that ends by its settle time with the TCP farther than ARRIVAL_TOLERANCE from its
  target did not arrive (a locked arm, an obstacle); one whose guarded leg stopped with the carried object
  farther than that above where it should rest met something on the way down.
"""

from __future__ import annotations

import numpy as np

from secrun.sim.objects import SceneObject

#: The least distance [m] a placement may lie from where its move was taking the object, horizontally.
PLACEMENT_TOLERANCE = 0.03
#: A move that ends farther than this from its target [m] did not arrive.
ARRIVAL_TOLERANCE = 0.02


def placement_tolerance(obj: SceneObject) -> float:
    """How far [m] ``obj`` may lie from where a move was taking it:
    PLACEMENT_TOLERANCE, or half the object's widest horizontal extent when that is more (a tray 40 cm
    across is put down where it should be when its centre is within 20 cm of it)."""
    return max(PLACEMENT_TOLERANCE, float(np.max(obj.half_size[:2])))


def horizontal_distance(a: np.ndarray, b: np.ndarray) -> float:
    """The distance [m] between two points, across (x, y)."""
    return float(np.hypot(a[0] - b[0], a[1] - b[1]))


__all__ = (
    "ARRIVAL_TOLERANCE",
    "PLACEMENT_TOLERANCE",
    "horizontal_distance",
    "placement_tolerance",
)
