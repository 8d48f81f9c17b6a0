"""The installed ``secrun`` console script, for the tests that run it as a user does (a subprocess)."""

from __future__ import annotations

import shutil
import sys
from pathlib import Path

#: The console script beside this interpreter (the venv's).
SECRUN = str(Path(sys.executable).parent / "secrun")


def secrun_script() -> str:
    """The console script installed beside this interpreter (the venv's), else the one on PATH."""
    found = SECRUN if Path(SECRUN).is_file() else shutil.which("secrun")
    assert found, "the secrun console script is not installed"
    return found
