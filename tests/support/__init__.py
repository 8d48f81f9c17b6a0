"""Helpers shared by the test folders, and the sweeps run from the repository root as
``python -m tests.support.NAME``."""
