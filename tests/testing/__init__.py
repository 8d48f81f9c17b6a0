"""secrun.testing: the pytest plugin and helpers for users' tests."""
