"""secrun's tests: a folder per package of runtime/secrun/ (tests/test_layout.py checks it), the helpers
they share in tests/support/, their shared fixtures in tests/conftest.py, their files in tests/data/.

Packages, so that two folders may hold test files of the same name, and the sweeps in tests/support/ run
from the repository root as ``python -m tests.support.NAME``.
"""
