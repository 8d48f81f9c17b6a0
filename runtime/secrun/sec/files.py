"""Chains from the files a user names (``secrun compare``, ``secrun library``): an action file's declared
chain, or the chain a run's trace shows.

A file ending in ``.jsonl`` is a trace (:func:`secrun.sec.trace.observed_chain`). Compared role-aware, its
chain is over the action's role pairs (the trace's bindings), its rows that never change kept, so that they
meet an action file's constant rows; role-free, over every pair of scene objects, rows that never change
dropped, as the paper compares segment pairs. Anything else is read as an action file.
"""

from __future__ import annotations

from pathlib import Path

from secrun.exceptions import ChainError
from secrun.sec.action import load_sec
from secrun.sec.chain import Sec
from secrun.sec.similarity import RowMatch
from secrun.sec.trace import observed_chain
from secrun.spec import load_file
from secrun.spec.library import action_files, file_kind

#: What marks a file as a trace rather than an action file.
TRACE_SUFFIX = ".jsonl"


def is_trace(path: str | Path) -> bool:
    """True for a run's trace (``.jsonl``), False for an action file."""
    return Path(path).suffix.lower() == TRACE_SUFFIX


def load_chain(path: str | Path, *, rows: RowMatch = RowMatch.LABELS) -> Sec:
    """The chain of an action file or of a trace, to be compared with ``rows``.

    Raises:
        SpecError: an action file that does not load, validate or lint (located).
        TraceFormatError: a trace that is not one, or of an older format (located).
        ChainError: the path does not exist.
    """
    path = Path(path)
    if not path.is_file():
        raise ChainError(f"{path}: no such file (give an action file or a trace .jsonl)")
    if not is_trace(path):
        return load_sec(path)
    by_roles = RowMatch(rows) is RowMatch.LABELS
    observed = observed_chain(path, roles=by_roles, drop_static=not by_roles).sec
    return observed.named(f"{observed.name or 'run'} ({path.name})")


def library_chains(folder: str | Path) -> list[Sec]:
    """The chains of every action file under ``folder`` (``scenes/``, ``tasks/`` and scene files left out),
    by name.

    Raises:
        ChainError: ``folder`` is not a folder, or holds no action file.
        SpecError: an action file that does not load (located).
    """
    folder = Path(folder)
    if not folder.is_dir():
        raise ChainError(f"{folder}: no such folder (give a folder of action files)")
    files, _ = action_files([folder])
    actions = [p for p in files if file_kind(p, load_file(p).data) == "action"]  # a scene kept elsewhere
    if not actions:
        raise ChainError(f"{folder}: no action files (*.yaml) in it")
    return sorted((load_sec(p) for p in actions), key=lambda s: s.name)


__all__ = ("TRACE_SUFFIX", "is_trace", "library_chains", "load_chain")
