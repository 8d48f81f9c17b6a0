"""The lint of action files with the check that needs chains compared: an action that repeats another of its
folder (``type-similar``, a warning; actions/README.md §10).

The spec layer lints one file at a time and cannot compare chains (it sits above this layer, docs/design.md
§2); :func:`lint_files` is its lint plus this check, and is what ``secrun lint`` runs. An action file's
library is the other action files in its folder. A file is type-similar to one of them when their role-aware
similarity (:data:`secrun.sec.RowMatch.LABELS`) reaches :data:`REPEATS`; a pair is not reported when either
file names the other under ``type_similar:`` (a repeat its author knows of: push and poke have one chain, told
apart by force and trajectory). The warning is located at the file's ``sec:`` key and names the most similar
action first.

Why role-aware and 85 %, not τ_E (65 %): role-free, put_on and take_down (rows swapped) and cut and stir
(constant rows apart) are 100 % alike, so it would flag actions that differ. Role-aware, τ_E would flag
actions that only share the grasp and its events, because ζ_t forgives surplus columns (pick_place ~ push
75 %, push_to ~ put_on 79 %); the chains that repeat another's events score 87.5 % (chop ~ cut) and more.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from pathlib import Path

from secrun.exceptions import SecrunError, SpecError
from secrun.sec.action import sec_of_action
from secrun.sec.chain import Sec
from secrun.sec.similarity import RowMatch, similarity_matrix
from secrun.spec import Action, Document, check_action_file, lint_file
from secrun.spec.library import ACTION_SUFFIXES, file_kind

#: The role-aware similarity [%] from which lint says an action repeats another of its folder.
REPEATS = 85.0
CODE = "type-similar"


@dataclass(frozen=True)
class Member:
    """An action file of a folder that loads without errors, with its chain."""

    path: Path
    action: Action
    doc: Document
    chain: Sec


def library(folder: Path) -> list[Member]:
    """The action files directly in ``folder`` that load without errors (others cannot be compared)."""
    members = []
    for path in sorted(p for p in folder.iterdir() if p.suffix in ACTION_SUFFIXES and p.is_file()):
        if file_kind(path) != "action":
            continue
        try:
            checked = check_action_file(path)
        except (SecrunError, OSError):
            continue
        if file_kind(path, checked.doc.data) == "action":
            members.append(Member(path, checked.action, checked.doc, sec_of_action(checked.action)))
    return members


def type_similar_warnings(member: Member, others: Sequence[Member]) -> list[SpecError]:
    """The ``type-similar`` warning of ``member`` against the other members of its folder (none or one)."""
    rest = [o for o in others if o.path.resolve() != member.path.resolve()]
    if not rest:
        return []
    scores = similarity_matrix([member.chain], [o.chain for o in rest], rows=RowMatch.LABELS)[0]
    mine = member.action
    found = sorted(
        (
            (-score, o.action.name)
            for o, score in zip(rest, scores, strict=True)
            if score >= REPEATS
            and o.action.name not in mine.type_similar
            and mine.name not in o.action.type_similar
        ),
    )
    if not found:
        return []
    (first, name), *more = found
    also = f" (also {', '.join(f'{n} {-s:.0f} %' for s, n in more)})" if more else ""
    mark = member.doc.locate(("sec",), key=True)
    message = (
        f"type-similar to {name} ({-first:.0f} %){also}: role by role, its chain repeats {name}'s events, so "
        "only what a chain does not show (trajectory, force) tells the two apart; if that is meant, say so "
        f"with type_similar: [{', '.join(n for _, n in found)}]"
    )
    return [SpecError(member.doc.path, mark.line, mark.col, CODE, message, severity="warning")]


def lint_files(paths: Iterable[str | Path]) -> list[SpecError]:
    """Every finding of each file, as :func:`secrun.spec.lint_file` gives them, and for an action without
    errors the ``type-similar`` warning against its folder; findings in file order within each file."""
    folders: dict[Path, list[Member]] = {}
    findings: list[SpecError] = []
    for raw in paths:
        path = Path(raw)
        own = lint_file(path)
        if not any(not f.is_warning for f in own):
            folder = path.parent.resolve()
            if folder not in folders:
                folders[folder] = library(path.parent) if path.parent.is_dir() else []
            member = next((m for m in folders[folder] if m.path.resolve() == path.resolve()), None)
            if member is not None:
                own = sorted(
                    own + type_similar_warnings(member, folders[folder]),
                    key=lambda e: (e.line, e.col, e.code),
                )
        findings += own
    return findings


def library_warnings(path: str | Path) -> list[SpecError]:
    """The ``type-similar`` warning of the action file at ``path`` against its folder (none or one)."""
    path = Path(path)
    members = library(path.parent)
    member = next((m for m in members if m.path.resolve() == path.resolve()), None)
    return type_similar_warnings(member, members) if member else []


__all__ = ("CODE", "REPEATS", "Member", "library", "library_warnings", "lint_files", "type_similar_warnings")
