"""Can the scene serve the action? Its first SEC column must hold in the settled scene, before the run.

A scene in which it does not (the cup already on the bucket for put_on) is bad input, reported in the
scene file's terms, rather than a run that fails its precondition.
"""

from __future__ import annotations

from secrun.exceptions import SecrunError
from secrun.sim.scene import BuiltScene
from secrun.sim.sensing import Sensing
from secrun.spec import PAIRS, RelationType, RelationValue, Role, pair_label


def check_first_column(built: BuiltScene, sensing: Sensing | None = None) -> tuple[RelationValue, ...]:
    """Sense once (after :func:`secrun.sim.scene.settle`) and check the action's first column holds.

    Returns:
        The sensed relations.

    Raises:
        SpecError: located at the scene file's object entry, naming each watched relation that differs.
        SecrunError: the scene was built without an action.
    """
    action = built.action
    if action is None:
        raise SecrunError("check_first_column needs a scene built for an action")
    sensing = sensing or Sensing(built)
    sensing.reset_rays()  # the start must be judged on the scene as it is now
    sensed = sensing.sense(built.data)
    expected = action.sec.columns()[0]
    wrong = [
        row
        for row, spec in enumerate(action.relations.rows())
        if spec.type is not RelationType.DONT_CARE and sensed[row] is not expected[row]
    ]
    if wrong:
        row = wrong[0]
        roles = [r for r in PAIRS[row] if r is not Role.TOOL and r is not Role.PLACE] or [PAIRS[row][0]]
        words = "; ".join(
            f"{pair_label(r)} reads {sensed[r].value}, S1 expects {expected[r].value} ({_names(built, r)})"
            for r in wrong
        )
        raise built.scene.error(
            ("objects", roles[0].value),
            "precondition",
            f"the scene does not match the first column of {action.name}: {words}",
        )
    return sensed


def _names(built: BuiltScene, row: int) -> str:
    a, b = PAIRS[row]
    name = {role: obj.name for role, obj in built.objects.items()}
    return f"{name.get(a, 'unbound')} and {name.get(b, 'unbound')}"


__all__ = ("check_first_column",)
