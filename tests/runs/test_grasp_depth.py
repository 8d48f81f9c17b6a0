"""A grasp leaves the held object hanging below the palm as deep as the container it is to go into.

A hand with short fingers (the Franka hand's tips end 4.7 cm below its palm, which is wider than the put_in
bin) that grips a small cube as low as its pads allow lands its palm on the bin's rim before the cube
reaches the floor: the move ends a few millimetres short and the cube never reads inside. The grasp then
goes higher on the object, as far as the pads still hold it; a hand with long fingers grasps as before.
"""

from __future__ import annotations

import pytest

from secrun.paths import ACTIONS
from secrun.runs.action import run_files
from secrun.spec.hand import GRASP_CLEARANCE, GRASP_HOLD, grasp_height
from secrun.spec.robot import load_robot, robot_names

#: The put_in scene's extremes: its smallest cube (0.9 x 4 cm) and its tallest bin (1.05 x 6 cm, its floor
#: 6 mm thick at that scale): the bin 5.67 cm deep inside.
CUBE, DEPTH = 0.036, 1.05 * (0.06 - 0.006)


@pytest.mark.parametrize("robot", robot_names())
def test_the_palm_clears_the_rim_with_the_object_on_the_floor(robot: str) -> None:
    hand = load_robot(robot).gripper
    z = grasp_height(hand, CUBE, 0.0, DEPTH)
    assert z + hand.palm_above_tcp >= DEPTH + GRASP_CLEARANCE - 1e-9, "the palm would land on the rim"
    assert z - hand.pad_below_tcp <= CUBE - GRASP_HOLD + 1e-9, "the pads would not hold the cube"
    if hand.palm_above_tcp >= DEPTH + GRASP_CLEARANCE:
        assert z == grasp_height(hand, CUBE, 0.0), "fingers long enough: the grasp is as without a container"


def test_the_panda_puts_the_smallest_cube_into_the_tallest_bin() -> None:
    # Seed 28 draws about that pair; before the grasp knew the depth the palm met the rim 4 mm short.
    result = run_files(ACTIONS / "put_in.yaml", seed=28, robot="panda")
    assert result.outcome.success, result.outcome.failure
