"""A task whose hand holds a tool from the start: the held object is placed between the open pads at home
and gripped as the world settles, by the single-action scene's own code, and every step uses it as its
tool; the hand is then no step's role, but still an object of the task."""

from __future__ import annotations

import mujoco
import numpy as np
import pytest

from secrun.exceptions import SpecError
from secrun.paths import ACTIONS, TASKS
from secrun.runs.task import step_actions_of
from secrun.sim.controller import Controller
from secrun.sim.scene import build_scene, grasp_held_tool, settle
from secrun.sim.task_scene import build_task_world, held_view, settle_task_world, step_view
from secrun.spec import Role, load_action, load_scene_file
from secrun.spec.task import load_task_file

TASK = TASKS / "slice_and_chop.yaml"


def _tool_in_tcp(model: mujoco.MjModel, data: mujoco.MjData, body: int, tcp: int) -> np.ndarray:
    """The tool's centre in the TCP's frame [m]."""
    return data.site_xmat[tcp].reshape(3, 3).T @ (data.xpos[body] - data.site_xpos[tcp])


def test_the_held_tool_is_placed_and_gripped_as_in_a_single_action_scene() -> None:
    world = build_task_world(load_task_file(TASK))
    settle_task_world(world)
    knife = world.objects["knife"]
    assert knife.held
    left, right = world.robot.touch(world.data)
    assert min(left, right) > 0.5  # both pads squeeze it
    # The cut scene holds the same knife: it sits where it sits there, relative to the TCP.
    action = load_action(ACTIONS / "cut.yaml")
    built = build_scene(load_scene_file(ACTIONS / "scenes" / "cut.yaml"), action)
    settle(built)
    tcp = world.robot.tcp_site
    here = _tool_in_tcp(world.model, world.data, knife.body, tcp)
    there = _tool_in_tcp(built.model, built.data, built.objects[Role.TOOL].body, built.robot.tcp_site)
    assert np.allclose(here, there, atol=1e-3), (here, there)


def test_each_step_sees_the_held_tool_as_its_tool_and_the_hand_as_no_role() -> None:
    task = load_task_file(TASK)
    world = build_task_world(task)
    for index, action in enumerate(step_actions_of(task)):
        view = step_view(world, index, action)
        assert view.held_tool() is not None and view.held_tool().name == "knife"
        assert "hand" not in {obj.name for obj in view.objects.values()}
        # As in a single held-tool scene: no pad sensors, the tool's pairs sensed like any object's.
        assert not any(first in ("left_pad", "right_pad") for first, _ in view.contact_sensors)
        assert ("tool", Role.OBJ1) in view.contact_sensors


def test_pads_that_do_not_grip_the_held_tool_are_located_at_the_tasks_object() -> None:
    world = build_task_world(load_task_file(TASK))
    controller = Controller(world.robot, world.data)
    controller.set_reference(world.robot.home, label="settle")
    controller.set_gripper(controller.robot.max_opening)  # let go of it
    controller.run(0.3)
    view = held_view(world)
    assert view is not None
    with pytest.raises(SpecError) as caught:
        grasp_held_tool(view, controller, duration=0.0)
    assert caught.value.code == "loose-grip"
    assert str(caught.value).startswith(f"{TASK}:8:7: loose-grip: objects.knife: the pads do not grip")
