"""Hostile action, scene and task files made from the library's own, and the sweep that counts what secrun
makes of many of them.

The fuzz tests (tests/spec/test_fuzz.py) drive these mutations with hypothesis; the sweep draws them from
seeded generators and runs them in 2 processes::

    python -m tests.support.mutants --actions 100000 --scenes 2000 --tasks 1000 [--keep DIR]

Each action mutant goes through ``secrun lint FILE`` and, when that is clean, ``secrun FILE`` (the machine
shown), both in this process through :func:`secrun.cli.main`; each scene mutant through ``secrun lint`` and,
when clean, what ``secrun ACTION --scene SCENE`` does before it runs: the scene loaded for its action, built
(its randomised variant for every other mutant) and settled in MuJoCo; each task mutant likewise, up to
its first step (the world built and settled, every step's view of it checked). The table counts the files
by exit code, and what must never happen: a traceback (any exception but secrun's own errors, or an
``internal-error`` finding), an unlocated line (an error that is not ``file:line:col: code: message``), a
Python warning. ``--keep DIR`` writes every mutant that did one of these, for a reproducer.

A mutant is one to four edits of one kind:

* text: a line dropped, duplicated, truncated or re-indented, a token inserted, a word replaced, a line
  ``key: token`` added (the key from the JSON Schemas);
* values: a scalar where it is written (a number scaled, put at an edge, or written oddly; a word or a
  boolean swapped for another), or a key renamed to another of the schema's;
* tree: a node of the data removed or replaced by random plain data or a raw token, or a schema key with
  such a value added to a mapping, then dumped back to YAML.

The vocabulary: the words of the files and the keys and enum values of the JSON Schemas, YAML punctuation,
anchors and aliases, tags (standard, unsafe, custom, verbatim, bare), numbers huge and odd (4,301 digits,
hex, octal, binary, underscored, sexagesimal, ``.inf``, ``.nan``, ``-0``, ``1e999``), YAML 1.1 booleans,
dates, and the characters that break lines or text (U+2028, U+2029, U+0085, NUL, BOM, tab).
"""

from __future__ import annotations

import argparse
import contextlib
import io
import json
import multiprocessing
import random
import re
import sys
import tempfile
import time
import traceback
import warnings
from collections import Counter
from collections.abc import Callable, Iterable, Iterator
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml

from secrun.exceptions import SecrunError, SpecError
from secrun.paths import ACTIONS, SCENES, SCHEMAS, TASKS
from secrun.spec import load_text

ACTION_TEXTS = {p.stem: p.read_text() for p in sorted(ACTIONS.glob("*.yaml"))}
SCENE_TEXTS = {p.stem: p.read_text() for p in sorted(SCENES.glob("*.yaml"))}
TASK_TEXTS = {p.stem: p.read_text() for p in sorted(TASKS.glob("*.yaml"))}

#: ``file:line:col: code: message`` on one line, line and column from 1.
LOCATED = re.compile(r"^.+?:[1-9][0-9]*:[1-9][0-9]*: [a-z]+(-[a-z]+)*: \S.*$")
#: Characters that end a line for ``str.splitlines`` (and so for whoever reads secrun's output).
_LINE_BREAKS = re.compile("[\n\r\x0b\x0c\x1c\x1d\x1e\x85\u2028\u2029]")


def _schema_words() -> tuple[list[str], list[str]]:
    """Every key (property name) and every enum value of the committed JSON Schemas."""
    keys: set[str] = set()
    values: set[str] = set()

    def walk(node: Any) -> None:
        if isinstance(node, dict):
            if isinstance(node.get("properties"), dict):
                keys.update(node["properties"])
            values.update(str(v) for v in node.get("enum", []))
            if "const" in node:
                values.add(str(node["const"]))
            for value in node.values():
                walk(value)
        elif isinstance(node, list):
            for value in node:
                walk(value)

    for path in sorted(SCHEMAS.glob("*.schema.json")):
        walk(json.loads(path.read_text()))
    return sorted(keys), sorted(values)


SCHEMA_KEYS, SCHEMA_VALUES = _schema_words()

TAGS = [
    "!!int",
    "!!float",
    "!!bool",
    "!!str",
    "!!null",
    "!!binary",
    "!!timestamp",
    "!!map",
    "!!seq",
    "!!set",
    "!!omap",
    "!!merge",
    "!!python/name:os.system",
    "!!python/object/apply:os.system",
    "!custom",
    "!include",
    "!",
    "!<tag:yaml.org,2002:int>",
    "!<!bar>",
]
NUMBERS = [
    "0",
    "-1",
    "-0",
    "-0.0",
    "+1",
    "1e309",
    "1e999",
    "-1e999",
    "1e-400",
    "1e-3",
    "1E3",
    ".5e3",
    ".inf",
    "-.inf",
    ".nan",
    ".NaN",
    "0x1F",
    "0x_",
    "0b101",
    "0b_",
    "0o17",
    "010",
    "08",
    "1_000",
    "1_000.5",
    "1:30",
    "1:30.5",
    "190:20:30",
    "9" * 400,
    "1" * 4301,
    "-" + "1" * 4301,
    "0x" + "f" * 3600,
    "1_" * 4300 + "1",
    "0b" + "1" * 15000,
    "1" * 4301 + ":30",
    "0." + "0" * 5000 + "1",
]
BOOLEANS = ["yes", "no", "on", "off", "y", "n", "Yes", "NO", "On", "OFF", "true", "False", "TRUE"]
BREAKS = ["\u2028", "\u2029", "\x85", "\ufeff", "\x00", "\t", "\r", "\r\n"]
#: Fragments a user might really type, and a hostile one would.
TOKENS = [
    "N",
    "T",
    "A",
    "X",
    "N T",
    "S1",
    "S9",
    "S0",
    "home",
    "-",
    ":",
    ": ",
    "[",
    "]",
    "{",
    "}",
    ",",
    "&a",
    "*a",
    "*missing",
    "<<: *a",
    "? ",
    "---",
    "...",
    "\n",
    "  ",
    "#",
    "'",
    '"',
    "|",
    ">",
    "%YAML 1.1",
    "%TAG ! tag:yaml.org,2002:",
    "~",
    "null",
    "2026-12-14",
    "2001-12-14t21:59:43.10-05:00",
    "\u00e9",
    "[bold]",
    "[/]",
    "%s",
    "{0}",
    *TAGS,
    *NUMBERS,
    *BOOLEANS,
    *BREAKS,
    *SCHEMA_KEYS,
    *SCHEMA_VALUES,
]
#: Absolute values a number is set to: zero, slivers, the edges of the models' ranges, and far beyond.
EDGES = [
    0.0,
    1e-9,
    1e-6,
    0.0002,
    0.0005,
    0.001,
    0.002,
    0.004,
    0.005,
    0.01,
    0.05,
    0.1,
    0.5,
    1.0,
    1.5,
    2.0,
    2.5,
    3.0,
    5.0,
    20.0,
    50.0,
    100.0,
    360.0,
    3000.0,
    1e6,
    -0.001,
    -1.0,
    -30.0,
    -3000.0,
]
SCALES = [0.0, -1.0, 1e-3, 0.01, 0.1, 0.5, 0.9, 1.1, 2.0, 10.0, 100.0, 1e6]
_ALPHABET = "abcxyz_019 -.:,[]{}#&*!|>'\"\\\t\u00e9\u4e2d\U0001f600\u2028\x85"


def _text(rng: random.Random, size: int = 8) -> str:
    return "".join(rng.choice(_ALPHABET) for _ in range(rng.randint(0, size)))


def _token(rng: random.Random) -> str:
    return rng.choice(TOKENS) if rng.random() < 0.85 else _text(rng)


def mutate_text(text: str, rng: random.Random) -> str:
    """One to four line-level edits of ``text``."""
    lines = text.splitlines(keepends=True)
    for _ in range(rng.randint(1, 4)):
        if not lines:
            break
        i = rng.randrange(len(lines))
        line = lines[i]
        kind = rng.choice(["drop", "duplicate", "insert", "replace", "truncate", "indent", "key"])
        if kind == "drop":
            del lines[i]
        elif kind == "duplicate":
            lines.insert(i, line)
        elif kind == "insert":
            at = rng.randint(0, len(line))
            lines[i] = line[:at] + _token(rng) + line[at:]
        elif kind == "replace":
            words = re.findall(r"[\w.+-]+", line)
            if words:
                lines[i] = line.replace(rng.choice(words), _token(rng), 1)
        elif kind == "truncate":
            lines[i] = line[: rng.randint(0, len(line))]
        elif kind == "indent":
            lines[i] = rng.choice(["", " ", "  ", "    ", "\t"]) + line.lstrip()
        else:
            indent = rng.choice(["", "  ", "    "])
            lines.insert(i, f"{indent}{rng.choice(SCHEMA_KEYS)}: {_token(rng)}\n")
    return "".join(lines)


SCHEMA_OF = {
    "action": json.loads((SCHEMAS / "action.schema.json").read_text()),
    "scene": json.loads((SCHEMAS / "scene.schema.json").read_text()),
    "task": json.loads((SCHEMAS / "task.schema.json").read_text()),
}


def _schema_at(root: dict[str, Any], path: tuple) -> dict[str, Any] | None:
    """The schema of the value at ``path`` in a file of schema ``root`` (the first member of a union that has
    the key or index), or None when the schema says nothing there."""

    def members(node: dict[str, Any]) -> list[dict[str, Any]]:
        if "$ref" in node:
            node = root["$defs"][node["$ref"].rsplit("/", 1)[1]]
        return [m for sub in node.get("anyOf", []) for m in members(sub)] or [node]

    node = root
    for part in path:
        inner = None
        for member in members(node):
            if isinstance(part, str):
                inner = member.get("properties", {}).get(part) or member.get("additionalProperties")
            elif part < len(member.get("prefixItems", [])):
                inner = member["prefixItems"][part]
            else:
                inner = member.get("items")
            if isinstance(inner, dict):
                break
        if not isinstance(inner, dict):
            return None
        node = inner
    return next((m for m in members(node) if m.get("type") in ("number", "integer") or "enum" in m), None)


def _in_range(schema: dict[str, Any], rng: random.Random) -> str:
    """A value the schema allows, most often at or next to an edge of its range."""
    low = schema.get("minimum", schema.get("exclusiveMinimum", -1e3))
    high = schema.get("maximum", schema.get("exclusiveMaximum", 1e3))
    tiny = (high - low) * 1e-6
    low += tiny if "exclusiveMinimum" in schema else 0.0
    high -= tiny if "exclusiveMaximum" in schema else 0.0
    value = rng.choice([low, high, low + tiny, high - tiny, rng.uniform(low, high)])
    return str(round(value)) if schema.get("type") == "integer" else repr(value)


def _number(value: float, rng: random.Random) -> str:
    """A number scaled, set to an edge, drawn at random, or written as an odd literal."""
    choice = rng.random()
    if choice < 0.4:
        # An earlier edit may have written a huge integer, which no float can scale.
        new: float = (float(value) if abs(value) < 1e300 else 1.0) * rng.choice(SCALES)
    elif choice < 0.7:
        new = rng.choice(EDGES)
    elif choice < 0.85:
        new = round(rng.uniform(-2.0, 2.0), 4)
    else:
        return rng.choice(NUMBERS + BOOLEANS + ["'0.1'", "~", ""])
    return repr(int(new)) if isinstance(value, int) and new == int(new) and abs(new) < 1e15 else repr(new)


def _allowed(schema: dict[str, Any], rng: random.Random) -> str:
    """A value ``schema`` allows: another member of its enum, or a number in its range."""
    return rng.choice([str(v) for v in schema["enum"]]) if "enum" in schema else _in_range(schema, rng)


def _replacement(value: Any, schema: dict[str, Any] | None, rng: random.Random) -> str:
    if schema is not None and rng.random() < 0.6:
        return _allowed(schema, rng)
    if isinstance(value, bool):
        return rng.choice(["true", "false", *BOOLEANS, "1", "0"])
    if isinstance(value, int | float):
        return _number(value, rng)
    return rng.choice(SCHEMA_VALUES) if rng.random() < 0.7 else _token(rng)


def mutate_values(text: str, rng: random.Random, kind: str = "action", *, allowed: bool = False) -> str:
    """One to four scalars (or keys) of ``text``, a file of ``kind``, rewritten where they are written: often
    (``allowed``: always) to another value its schema allows, at an edge of a range or another member of an
    enum, so that the file still loads and its oddity reaches what comes after the schema."""
    schema = SCHEMA_OF[kind]
    try:
        doc = load_text(text, "mutant.yaml")
    except SpecError:
        return text
    paths = [path for path, written in doc.scalars.items() if written and path in doc.values]
    if allowed:
        paths = [path for path in paths if _schema_at(schema, path) is not None]
    edits = []
    for path in rng.sample(paths, min(len(paths), rng.randint(1, 3 if allowed else 4))):
        if not allowed and rng.random() < 0.15 and path in doc.keys:
            edits.append((doc.keys[path], str(path[-1]), rng.choice(SCHEMA_KEYS)))
            continue
        at_path = _schema_at(schema, path)
        # With ``allowed`` every path left has a schema.
        new = _allowed(at_path, rng) if allowed else _replacement(value_at(doc.data, path), at_path, rng)  # type: ignore[arg-type]
        edits.append((doc.values[path], doc.scalars[path], new))
    lines = text.split("\n")
    # From the last to the first, so that an edit never moves the place of one still to come.
    for mark, old, new in sorted(edits, key=lambda e: (e[0].line, e[0].col), reverse=True):
        line, at = lines[mark.line - 1], mark.col - 1
        if line[at : at + len(old)] == old:  # not a scalar written over several lines
            lines[mark.line - 1] = line[:at] + new + line[at + len(old) :]
    return "\n".join(lines)


def value_at(node: Any, path: tuple) -> Any:
    """The node of plain data ``node`` at key path ``path``."""
    for part in path:
        node = node[part]
    return node


def _plain(rng: random.Random, depth: int = 0) -> Any:
    """Random plain data: what any YAML file could hold."""
    kind = rng.randrange(9 if depth < 2 else 7)
    if kind == 0:
        return None
    if kind == 1:
        return rng.random() < 0.5
    if kind == 2:
        return rng.choice([0, 1, -1, 2, 7, 99, 2**31, -(2**63), 10**18])
    if kind == 3:
        return rng.choice([0.0, -0.0, 0.5, 1e-300, 1e300, float("inf"), float("-inf"), float("nan")])
    if kind == 4:
        return _text(rng)
    if kind in (5, 6):
        return rng.choice(TOKENS)
    if kind == 7:
        return [_plain(rng, depth + 1) for _ in range(rng.randint(0, 4))]
    return {_token(rng): _plain(rng, depth + 1) for _ in range(rng.randint(0, 4))}


def _paths(node: Any, prefix: tuple = ()) -> list[tuple]:
    out = [prefix]
    if isinstance(node, dict):
        for key, value in node.items():
            out += _paths(value, (*prefix, key))
    elif isinstance(node, list):
        for i, value in enumerate(node):
            out += _paths(value, (*prefix, i))
    return out


def _replace(node: Any, path: tuple, value: Any) -> Any:
    if not path:
        return value
    head, rest = path[0], path[1:]
    if isinstance(node, dict):
        return {**node, head: _replace(node[head], rest, value)}
    copy = list(node)
    copy[head] = _replace(copy[head], rest, value)
    return copy


#: libyaml's loader and dumper where PyYAML has them: the tree mutations only need the data, not its places.
_FAST_LOADER = getattr(yaml, "CSafeLoader", yaml.SafeLoader)
_FAST_DUMPER = getattr(yaml, "CSafeDumper", yaml.SafeDumper)


def mutate_tree(text: str, rng: random.Random) -> str:
    """One to three nodes of ``text``'s data removed, replaced or added, dumped back to YAML."""
    data = yaml.load(text, Loader=_FAST_LOADER)
    raw: dict[str, str] = {}

    def value() -> Any:
        if rng.random() < 0.3:
            # A placeholder the dump writes as a plain word, then swapped for the token's own text.
            placeholder = f"rawtoken{len(raw)}x"
            raw[placeholder] = rng.choice(TAGS + NUMBERS + BOOLEANS + BREAKS) + rng.choice(["", " x", " ''"])
            return placeholder
        return _plain(rng)

    for _ in range(rng.randint(1, 3)):
        path = rng.choice(_paths(data))
        node = value_at(data, path)
        parent = value_at(data, path[:-1]) if path else None
        choice = rng.random()
        if choice < 0.3 and isinstance(parent, dict):
            data = _replace(data, path[:-1], {k: v for k, v in parent.items() if k != path[-1]})
        elif choice < 0.6 and isinstance(node, dict):
            data = _replace(data, path, {**node, rng.choice(SCHEMA_KEYS): value()})
        else:
            data = _replace(data, path, value())
    dumped = yaml.dump(data, Dumper=_FAST_DUMPER, allow_unicode=True, sort_keys=False)
    for placeholder, token in raw.items():
        dumped = dumped.replace(placeholder, token)
    return dumped


MUTATIONS: dict[str, Callable[[str, random.Random], str]] = {
    "text": mutate_text,
    "values": mutate_values,
    "tree": mutate_tree,
}


def action_mutant(index: int, seed: int = 0) -> tuple[str, str]:
    """The ``index``-th mutant of the library's actions: (its action's stem, its text)."""
    rng = random.Random(f"action-{seed}-{index}")
    stem = rng.choice(sorted(ACTION_TEXTS))
    kind = rng.choice(sorted(MUTATIONS))
    return stem, MUTATIONS[kind](ACTION_TEXTS[stem], rng)


def scene_mutant(index: int, seed: int = 0) -> tuple[str, str]:
    """The ``index``-th mutant of the library's scenes, most of them of values the schema allows so that they
    reach the physics: (its scene's stem, its text)."""
    rng = random.Random(f"scene-{seed}-{index}")
    stem = rng.choice(sorted(SCENE_TEXTS))
    kind = rng.choices(["allowed", "values", "tree", "text"], weights=[8, 1, 1, 1])[0]
    if kind in ("allowed", "values"):
        return stem, mutate_values(SCENE_TEXTS[stem], rng, "scene", allowed=kind == "allowed")
    return stem, MUTATIONS[kind](SCENE_TEXTS[stem], rng)


def task_mutant(index: int, seed: int = 0) -> tuple[str, str]:
    """The ``index``-th mutant of the shipped tasks, most of them of values the schema allows so that they
    reach the physics: (its task's stem, its text)."""
    rng = random.Random(f"task-{seed}-{index}")
    stem = rng.choice(sorted(TASK_TEXTS))
    kind = rng.choices(["allowed", "values", "tree", "text"], weights=[8, 1, 1, 1])[0]
    if kind in ("allowed", "values"):
        return stem, mutate_values(TASK_TEXTS[stem], rng, "task", allowed=kind == "allowed")
    return stem, MUTATIONS[kind](TASK_TEXTS[stem], rng)


def unlocated(lines: Iterable[str]) -> list[str]:
    """The lines of secrun's output that should be located findings and are not."""
    return [line for line in lines if not LOCATED.match(line)]


def check_finding(finding: SpecError) -> None:
    """A finding is located on one line, and is no bug of secrun's (its traceback is raised if it is)."""
    if finding.code == "internal-error" and finding.__cause__ is not None:
        raise finding.__cause__
    text = str(finding)
    assert finding.line >= 1 and finding.col >= 1, text
    assert not _LINE_BREAKS.search(text) and LOCATED.match(text), repr(text)


@dataclass
class Tally:
    """What one corpus of mutants came to."""

    files: int = 0
    exits: Counter[int] = field(default_factory=Counter)
    passed: int = 0
    refused: int = 0
    built: int = 0
    tracebacks: int = 0
    unlocated: int = 0
    warnings: int = 0
    seconds: float = 0.0
    #: Distinct problems (the traceback's last line, the unlocated line, the warning) -> one mutant's text.
    problems: dict[str, tuple[str, str]] = field(default_factory=dict)

    def add(self, other: Tally) -> None:
        self.files += other.files
        self.exits.update(other.exits)
        for name in ("passed", "refused", "built", "tracebacks", "unlocated", "warnings"):
            setattr(self, name, getattr(self, name) + getattr(other, name))
        for problem, case in other.problems.items():
            self.problems.setdefault(problem, case)

    def cells(self) -> tuple[int, ...]:
        """The row of :data:`COLUMNS`."""
        return (
            self.files,
            self.exits[0],
            self.exits[1],
            self.exits[2],
            self.passed,
            self.refused,
            self.built,
            self.tracebacks,
            self.unlocated,
            self.warnings,
        )

    def note(self, kind: str, problem: str, stem: str, text: str) -> None:
        setattr(self, kind, getattr(self, kind) + 1)
        self.problems.setdefault(f"{kind}: {problem[:300]}", (stem, text))


def _last_line(exc: BaseException) -> str:
    return traceback.format_exception_only(type(exc), exc)[-1].strip()


def _cli(argv: list[str]) -> tuple[int, list[str], list[str], BaseException | None]:
    """``secrun ARGV`` in this process: exit code, stdout and stderr lines, and what escaped it."""
    from secrun.cli import main

    out, err = io.StringIO(), io.StringIO()
    escaped: BaseException | None = None
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        try:
            code = main(argv)
        except SystemExit as exc:
            code = exc.code if isinstance(exc.code, int) else 2
        except Exception as exc:
            code, escaped = -1, exc
    return code, out.getvalue().splitlines(), err.getvalue().splitlines(), escaped


def _judge_lint(tally: Tally, path: Path, stem: str, text: str) -> int:
    """``secrun lint PATH``: its exit code, with whatever it did that it must not counted."""
    code, out, err, escaped = _cli(["lint", str(path)])
    if escaped is not None:
        tally.note("tracebacks", _last_line(escaped), stem, text)
        return code
    for line in out:
        if ": internal-error: " in line:
            tally.note("tracebacks", line.split(": internal-error: ", 1)[1], stem, text)
    # stderr holds the summary line ("1 file(s) checked, ...") and nothing else.
    for line in unlocated(out) + [line for line in err if "file(s) checked" not in line]:
        tally.note("unlocated", line, stem, text)
    tally.exits[code] += 1
    return code


def judge_actions(indices: range, seed: int = 0) -> Tally:
    """Each action mutant through ``secrun lint FILE``, and ``secrun FILE`` when the lint is clean."""
    tally = Tally()
    began = time.perf_counter()
    with tempfile.TemporaryDirectory() as folder:
        for index in indices:
            stem, text = action_mutant(index, seed)
            path = Path(folder) / f"{stem}.yaml"
            path.write_text(text, encoding="utf-8", errors="surrogatepass")
            tally.files += 1
            if _judge_lint(tally, path, stem, text) != 0:
                continue
            code, out, err, escaped = _cli([str(path)])
            if escaped is not None:
                tally.note("tracebacks", _last_line(escaped), stem, text)
            elif code != 0:
                tally.refused += 1
            else:
                tally.passed += 1
            for line in unlocated(line.removeprefix("secrun: ") for line in err):
                tally.note("unlocated", line, stem, text)
    tally.seconds = time.perf_counter() - began
    return tally


def _judge_built(
    indices: range,
    seed: int,
    folder_name: str,
    mutant: Callable[[int, int], tuple[str, str]],
    prepare: Callable[[Path, str, Any, Tally], None],
) -> Tally:
    """Each mutant through ``secrun lint FILE`` (written in a folder ``folder_name``, so the lint reads it as
    such a file); when clean, ``prepare(path, stem, rng, tally)`` does what a run does before it starts (the
    randomised variant, ``rng``, for odd indices), counting ``tally.built`` once built. A secrun error is a
    refusal, whose lines must be located; anything else a traceback; every Python warning is counted."""
    import numpy as np

    tally = Tally()
    began = time.perf_counter()
    with tempfile.TemporaryDirectory() as folder:
        (Path(folder) / folder_name).mkdir()
        for index in indices:
            stem, text = mutant(index, seed)
            path = Path(folder) / folder_name / f"{stem}.yaml"
            path.write_text(text, encoding="utf-8", errors="surrogatepass")
            tally.files += 1
            if _judge_lint(tally, path, stem, text) != 0:
                continue
            rng = np.random.default_rng(index) if index % 2 else None
            with warnings.catch_warnings(record=True) as caught:
                warnings.simplefilter("always")
                try:
                    prepare(path, stem, rng, tally)
                    tally.passed += 1
                except SecrunError as exc:
                    tally.refused += 1
                    for line in unlocated(str(exc).splitlines()):
                        tally.note("unlocated", f"{type(exc).__name__}: {line}", stem, text)
                except Exception as exc:
                    tally.note("tracebacks", _last_line(exc), stem, text)
            for warning in caught:
                tally.note("warnings", f"{warning.category.__name__}: {warning.message}", stem, text)
    tally.seconds = time.perf_counter() - began
    return tally


def judge_scenes(indices: range, seed: int = 0) -> Tally:
    """Each scene mutant through ``secrun lint FILE``; when clean, loaded for its action, built (the
    randomised variant for odd indices) and settled, as a run does before the action starts."""
    from secrun.sim.scene import build_scene, settle
    from secrun.spec import load_action, load_scene_for

    actions = {stem: load_action(ACTIONS / f"{stem}.yaml") for stem in SCENE_TEXTS}

    def prepare(path: Path, stem: str, rng: Any, tally: Tally) -> None:
        built = build_scene(load_scene_for(path, actions[stem]), actions[stem], rng)
        tally.built += 1
        settle(built)

    return _judge_built(indices, seed, "scenes", scene_mutant, prepare)


def judge_tasks(indices: range, seed: int = 0) -> Tally:
    """Each task mutant through ``secrun lint FILE``; when clean, what ``secrun task FILE`` does before its
    first step runs (:func:`secrun.runs.task.prepare_task_world`: the world built, the randomised variant for
    odd indices, settled, and what the file fixes checked)."""
    from secrun.runs.task import prepare_task_world, step_actions_of
    from secrun.spec.task import load_task_file

    def prepare(path: Path, stem: str, rng: Any, tally: Tally) -> None:
        task = load_task_file(path)
        prepare_task_world(task, step_actions_of(task), rng)
        tally.built += 1  # built, settled and checked: a task's `built` is its `next: ok`

    return _judge_built(indices, seed, "tasks", task_mutant, prepare)


def _chunks(total: int, size: int) -> Iterator[range]:
    for start in range(0, total, size):
        yield range(start, min(total, start + size))


def sweep(actions: int, scenes: int, tasks: int = 0, *, jobs: int = 2, seed: int = 0) -> dict[str, Tally]:
    """Judge ``actions`` action mutants, ``scenes`` scene mutants and ``tasks`` task mutants, in ``jobs``
    processes (spawned)."""
    tallies = {"actions": Tally(), "scenes": Tally(), "tasks": Tally()}
    work = [("actions", judge_actions, r) for r in _chunks(actions, 500)]
    work += [("scenes", judge_scenes, r) for r in _chunks(scenes, 50)]
    work += [("tasks", judge_tasks, r) for r in _chunks(tasks, 50)]
    began = time.perf_counter()
    if jobs == 1:
        results = (judge(r, seed) for _, judge, r in work)
        for (corpus, _, _), tally in zip(work, results, strict=True):
            tallies[corpus].add(tally)
    else:
        with multiprocessing.get_context("spawn").Pool(jobs) as pool:
            pending = [(corpus, pool.apply_async(judge, (r, seed))) for corpus, judge, r in work]
            for done, (corpus, result) in enumerate(pending, 1):
                tallies[corpus].add(result.get())
                print(f"\r{done}/{len(pending)} chunks", end="", file=sys.stderr, flush=True)
            print(file=sys.stderr)
    wall = time.perf_counter() - began
    for tally in tallies.values():
        tally.seconds = wall
    return tallies


#: The table's columns: the lint's exit codes, then the next step for the files it passed (``secrun FILE``
#: for an action; loading for its action, building and settling for a scene), then what must never happen.
COLUMNS = (
    "files",
    "clean (0)",
    "findings (1)",
    "bad input (2)",
    "next: ok",
    "next: refused (2)",
    "built",
    "tracebacks",
    "unlocated",
    "warnings",
)


def table(tallies: dict[str, Tally]) -> str:
    """The counts as a plain-text table (for a terminal and for a note alike)."""
    rows = [["corpus", *COLUMNS]] + [[corpus, *map(str, t.cells())] for corpus, t in tallies.items()]
    widths = [max(map(len, column)) for column in zip(*rows, strict=True)]
    lines = [
        "  ".join(
            cell.rjust(w) if i else cell.ljust(w) for i, (cell, w) in enumerate(zip(row, widths, strict=True))
        )
        for row in rows
    ]
    lines.insert(1, "  ".join("-" * w for w in widths))
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("--actions", type=int, default=100_000, help="action mutants to lint")
    parser.add_argument("--scenes", type=int, default=2_000, help="scene mutants to lint, build and settle")
    parser.add_argument("--tasks", type=int, default=1_000, help="task mutants to lint, build and settle")
    parser.add_argument("--jobs", type=int, default=2, help="processes")
    parser.add_argument("--seed", type=int, default=0, help="draws another set of mutants")
    parser.add_argument("--keep", type=Path, help="write each distinct problem's mutant into this folder")
    args = parser.parse_args(argv)
    tallies = sweep(args.actions, args.scenes, args.tasks, jobs=args.jobs, seed=args.seed)
    print(table(tallies))
    print(
        f"{sum(t.files for t in tallies.values())} files in {tallies['actions'].seconds:.0f} s, "
        f"{args.jobs} process(es), seed {args.seed}"
    )
    problems = [(corpus, p, case) for corpus, t in tallies.items() for p, case in t.problems.items()]
    for n, (corpus, problem, (stem, text)) in enumerate(problems, 1):
        print(f"{corpus} {stem}: {problem}")
        if args.keep:
            args.keep.mkdir(parents=True, exist_ok=True)
            name = f"{corpus}_{n:03d}_{stem}.yaml"
            (args.keep / name).write_text(f"# {problem}\n{text}", encoding="utf-8", errors="surrogatepass")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
