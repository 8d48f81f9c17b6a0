"""The false-alarm perturbations of a run, drawn from its seed (tests/runs/test_false_alarms.py runs them;
the camera sphere and the false-alarm sweep add them to their runs):

- flicker on every watched row, in bursts one sample shorter than the debounce window (then one true
  sample), starting on 5 % of the samples;
- 1 mm (one sigma, per axis) of noise on every object position a primitive aims at;
- every object's mass and friction scaled by a factor in [0.8, 1.2].
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from secrun.fsm import compile_file
from secrun.paths import default_scene_path
from secrun.spec.scene import BUILTIN_SHAPES, ObjectShape, load_scene_file

#: Flicker bursts start on this share of the samples.
FLICKER_P = 0.05
#: Pose noise, one sigma per axis [m]; mass and friction factors lie within 1 ± this.
POSE_NOISE = 0.001
SPREAD = 0.2


def perturbations(path: Path, seed: int) -> list[str]:
    """The faults of one run (see the module docstring), drawn from ``seed``."""
    machine = compile_file(path)
    rng = np.random.default_rng([seed, 8])
    burst = machine.debounce - 1
    faults = [f"flicker:row=R{r + 1},p={FLICKER_P},burst={burst},gap=1" for r in machine.watched]
    faults.append(f"noise:sigma={POSE_NOISE}")
    scene = load_scene_file(default_scene_path(path))
    for role, obj in scene.objects.bound().items():
        if obj.shape in BUILTIN_SHAPES or obj.shape is ObjectShape.CONTENT:
            continue
        mass, friction = rng.uniform(1 - SPREAD, 1 + SPREAD, 2)
        faults += [
            f"mass:role={role.value},scale={mass:.3f}",
            f"friction:role={role.value},scale={friction:.3f}",
        ]
    return faults
