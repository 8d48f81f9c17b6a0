"""The hand as the checks without physics see it: where its pads are, and how the primitives use them.

The numbers are the robot model's (robots/kuka_lwr4/lwr4.xml) and the primitives' (runtime/secrun/sim/
primitives), written here so that ``secrun lint`` can tell where the pads go without loading MuJoCo;
tests/test_inside_solid.py checks that each equals the model's or the primitive's own.

Frames: world. The gripper points down; its yaw ψ turns the TCP about world z, the finger stroke (TCP y)
then runs along ``(-sin ψ, cos ψ)`` and the TCP x along ``(-cos ψ, -sin ψ)``; at home ψ = 0.
"""

from __future__ import annotations

import numpy as np

#: The pads reach this far below the TCP [m]: 4 cm tall, centred on it; nothing of the hand is lower.
PAD_BELOW_TCP = 0.02
#: Half a pad's extent along the TCP x axis [m] (the fingers' half thickness: a push's contact face).
PAD_HALF_WIDTH = 0.01
#: A pad's thickness along the stroke, from its face outwards [m].
PAD_THICKNESS = 0.006
#: How deep the pads reach below an object's top for a grasp ``at`` it [m].
GRASP_DEPTH = 0.025
#: Least height of the pads' lower ends above the surface an object stands on, in a grasp [m].
GRASP_CLEARANCE = 0.005
#: The widest opening between the pads [m].
MAX_OPENING = 0.10
#: The opening between the pads at home [m] (the ``home`` keyframe).
HOME_OPENING = 0.09
#: How far ``ungrasp`` opens beyond where the pads let go [m].
RELEASE_MARGIN = 0.02
#: The TCP's yaw at home [rad].
HOME_YAW = 0.0


def stroke(yaw: float) -> np.ndarray:
    """The finger stroke's horizontal direction (TCP y) at TCP yaw ``yaw`` [rad]."""
    return np.array([-np.sin(yaw), np.cos(yaw)])


def pad_points(tcp: np.ndarray, yaw: float, half_opening: float) -> np.ndarray:
    """World points on the lower faces of both pads [m]: each face's corners and centre.

    Args:
        tcp: the TCP, world [m]. yaw: the TCP's yaw [rad]. half_opening: each pad face's distance from the
            TCP along the stroke [m] (half the opening between the pads).
    """
    along = stroke(yaw)
    across = np.array([along[1], -along[0]])
    points = []
    for side in (-1.0, 1.0):
        for depth in (0.0, PAD_THICKNESS / 2, PAD_THICKNESS):
            for width in (-PAD_HALF_WIDTH, 0.0, PAD_HALF_WIDTH):
                xy = tcp[:2] + side * (half_opening + depth) * along + width * across
                points.append([xy[0], xy[1], tcp[2] - PAD_BELOW_TCP])
    return np.array(points)


def grasp_height(top: float, bottom: float) -> float:
    """World z of the TCP in a grasp of an object from ``bottom`` to ``top`` [m]: the pads' lower ends
    :data:`GRASP_DEPTH` below its top, but no nearer than :data:`GRASP_CLEARANCE` to what it stands on."""
    return max(top - GRASP_DEPTH, bottom + PAD_BELOW_TCP + GRASP_CLEARANCE)


__all__ = (
    "GRASP_CLEARANCE",
    "GRASP_DEPTH",
    "HOME_OPENING",
    "HOME_YAW",
    "MAX_OPENING",
    "PAD_BELOW_TCP",
    "PAD_HALF_WIDTH",
    "PAD_THICKNESS",
    "RELEASE_MARGIN",
    "grasp_height",
    "pad_points",
    "stroke",
)
