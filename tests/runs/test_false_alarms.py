"""No false alarms: ordinary imperfections of a real scene must not fail an action that goes as it should.

Each run takes the scene's randomised variant of its seed and adds, drawn from the same seed
(tests/support/perturbations.py):

- flicker on every watched row, in bursts one sample shorter than the debounce window (then one true
  sample), starting on 5 % of the samples;
- 1 mm (one sigma, per axis) of noise on every object position a primitive aims at;
- every object's mass and friction scaled by a factor in [0.8, 1.2].

CI runs a few seeds per action; ``-m slow`` runs 50 more per action. The action must succeed in every one.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from secrun.fsm import compile_file
from secrun.paths import ACTIONS
from secrun.runs.action import run_files
from secrun.testing import describe
from tests.support.perturbations import SPREAD, perturbations

ACTION_FILES = sorted(ACTIONS.glob("*.yaml"))
CI_SEEDS = range(2)
SLOW_SEEDS = range(100, 150)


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
