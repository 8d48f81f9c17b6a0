"""The test fixtures on disk: tests/data/, whichever folder the test that reads them sits in."""

from __future__ import annotations

from pathlib import Path

#: The checkout these tests sit in (actions/, robots/, schemas/, the README).
REPO = Path(__file__).parents[2]
#: tests/data/: the fixtures of bad input and the small action libraries the tests run.
DATA = REPO / "tests" / "data"
#: Bad action files, each ``error_<reason>.yaml`` opening with ``# expect: CODE LINE:COL FRAGMENT``.
INVALID = DATA / "invalid"
#: Bad scene files, the same way.
INVALID_SCENES = DATA / "invalid_scenes"
#: Bad task files, the same way.
INVALID_TASKS = DATA / "invalid_tasks"
#: Action files that each give one lint warning (``warn_<reason>.yaml``).
WARNINGS = DATA / "warnings"
#: Small action libraries whose scenes put something inside a solid.
INSIDE_SOLID = DATA / "inside_solid"
#: Scenes the camera sphere adds to the shipped ones.
VISION = DATA / "vision"
#: A task whose first step (pick_place) fails in S3.
ONTO_THE_BUCKET = DATA / "failing_tasks" / "onto_the_bucket.yaml"
#: A user's action, beside its scene: a cube taken out of an open box.
TAKE_OUT = DATA / "take_out" / "take_out.yaml"
