"""The hand as the checks without physics see it: where its pads are, and how the primitives use them.

The hand's geometry is its robot's description (:mod:`secrun.spec.robot`), read here so that
``secrun lint`` can tell where the pads go without loading MuJoCo; the numbers below are the primitives'
own policy (``secrun.sim.primitives`` reads them from here). tests/robots checks each description against
its model.

Frames: world. The gripper points down; its yaw ψ turns the TCP about world z, the finger stroke (TCP y)
then runs along ``(-sin ψ, cos ψ)`` and the TCP x along ``(-cos ψ, -sin ψ)``.
"""

from __future__ import annotations

import numpy as np

from secrun.spec.robot import Hand

#: How deep the pads reach below an object's top for a grasp ``at`` it [m].
GRASP_DEPTH = 0.025
#: Least height of the pads' lower ends above the surface an object stands on, in a grasp [m].
GRASP_CLEARANCE = 0.005
#: The least the pads reach below an object's top when a grasp is raised for a deep container [m].
GRASP_HOLD = 0.01
#: How far ``ungrasp`` opens beyond where the pads let go [m].
RELEASE_MARGIN = 0.02


def stroke(yaw: float) -> np.ndarray:
    """The finger stroke's horizontal direction (TCP y) at TCP yaw ``yaw`` [rad]."""
    return np.array([-np.sin(yaw), np.cos(yaw)])


def pad_points(hand: Hand, tcp: np.ndarray, yaw: float, half_opening: float) -> np.ndarray:
    """World points on the lower faces of both pads [m]: each face's corners and centre.

    Args:
        hand: the robot's hand. tcp: the TCP, world [m]. yaw: the TCP's yaw [rad]. half_opening: each pad
            face's distance from the TCP along the stroke [m] (half the opening between the pads).
    """
    along = stroke(yaw)
    across = np.array([along[1], -along[0]])
    points = []
    for side in (-1.0, 1.0):
        for depth in (0.0, hand.pad_thickness / 2, hand.pad_thickness):
            for width in (-hand.pad_half_width, 0.0, hand.pad_half_width):
                xy = tcp[:2] + side * (half_opening + depth) * along + width * across
                points.append([xy[0], xy[1], tcp[2] - hand.pad_below_tcp])
    return np.array(points)


def grasp_height(hand: Hand, top: float, bottom: float, depth: float = 0.0) -> float:
    """World z of the TCP in a grasp of an object from ``bottom`` to ``top`` [m]: the pads' lower ends
    :data:`GRASP_DEPTH` below its top, but no nearer than :data:`GRASP_CLEARANCE` to what it stands on.

    ``depth`` [m] is how deep a container is that the object is to be put into: the object must then hang
    that far below the palm (and :data:`GRASP_CLEARANCE` more), or the palm lands on the rim before the
    object reaches the floor. A hand whose fingers are short next to the container's depth grasps higher
    for it, as far as the pads still reach :data:`GRASP_HOLD` below the object's top."""
    z = max(top - GRASP_DEPTH, bottom + hand.pad_below_tcp + GRASP_CLEARANCE)
    hang = bottom + depth + GRASP_CLEARANCE - hand.palm_above_tcp
    return max(z, min(hang, top + hand.pad_below_tcp - GRASP_HOLD))


__all__ = (
    "GRASP_CLEARANCE",
    "GRASP_DEPTH",
    "GRASP_HOLD",
    "RELEASE_MARGIN",
    "grasp_height",
    "pad_points",
    "stroke",
)
