"""A bug, reported as a finding: an exception secrun did not mean to raise while checking a file becomes
that file's located ``internal-error``, so that checking many files still reports every other file's
findings and no traceback reaches the user.
"""

from __future__ import annotations

from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

from secrun.exceptions import SecrunError, SpecError


def internal_error(path: str | Path, exc: Exception) -> SpecError:
    """The located finding for an exception secrun did not mean to raise while checking ``path`` (a bug):
    ``internal-error`` at 1:1 with the exception's one-line text, so that it reads as the file's finding.
    Its ``__cause__`` is ``exc``, whose traceback says where the bug is."""
    text = " ".join(str(exc).split("\n")[0].split())[:200] or "(no message)"
    error = SpecError(
        path,
        1,
        1,
        "internal-error",
        f"secrun failed while checking this file: {type(exc).__name__}: {text}; this is a bug in secrun, "
        "please report it with the file",
    )
    error.__cause__ = exc
    return error


@contextmanager
def internal_errors_located(path: str | Path) -> Iterator[None]:
    """Raise any exception but a :class:`SecrunError` from the block as :func:`internal_error` of ``path``."""
    try:
        yield
    except SecrunError:
        raise
    except Exception as exc:
        raise internal_error(path, exc) from exc
