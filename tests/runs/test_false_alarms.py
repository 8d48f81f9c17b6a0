"""No false alarms: ordinary imperfections of a real scene must not fail an action that goes as it should.

Each run takes the scene's randomised variant of its seed and adds, drawn from the same seed:

- flicker on every watched row, in bursts one sample shorter than the debounce window (then one true
  sample), starting on 5 % of the samples;
- 1 mm (one sigma, per axis) of noise on every object position a primitive aims at;
- every object's mass and friction scaled by a factor in [0.8, 1.2].

CI runs a few seeds per action; ``-m slow`` runs 50 more per action. The action must succeed in every one.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from secrun.fsm import compile_file
from secrun.paths import ACTIONS, default_scene_path
from secrun.runs.action import run_files
from secrun.spec.scene import BUILTIN_SHAPES, ObjectShape, load_scene_file
from secrun.testing import describe

ACTION_FILES = sorted(ACTIONS.glob("*.yaml"))
CI_SEEDS = range(2)
SLOW_SEEDS = range(100, 150)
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


def _check(path: Path, seed: int) -> None:
    faults = perturbations(path, seed)
    result = run_files(path, seed=seed, faults=faults)
    assert result.outcome.success, f"seed {seed}, {faults}:\n{describe(result)}"
    assert all(f.onset is not None for f in result.faults), "every perturbation acted"


@pytest.mark.parametrize("seed", CI_SEEDS)
@pytest.mark.parametrize("path", ACTION_FILES, ids=[p.stem for p in ACTION_FILES])
def test_no_false_alarm(path: Path, seed: int) -> None:
    _check(path, seed)


@pytest.mark.slow
@pytest.mark.parametrize("seed", SLOW_SEEDS)
@pytest.mark.parametrize("path", ACTION_FILES, ids=[p.stem for p in ACTION_FILES])
def test_no_false_alarm_in_many_seeds(path: Path, seed: int) -> None:
    _check(path, seed)


def test_the_perturbations_are_drawn_from_the_seed() -> None:
    put_on = ACTIONS / "put_on.yaml"
    a, b, c = perturbations(put_on, 1), perturbations(put_on, 1), perturbations(put_on, 2)
    assert a == b != c
    assert sum(f.startswith("flicker:") for f in a) == len(compile_file(put_on).watched)
    scales = [float(f.rsplit("=", 1)[1]) for f in a if f.startswith(("mass:", "friction:"))]
    assert len(scales) == 4 and all(1 - SPREAD <= s <= 1 + SPREAD for s in scales)
